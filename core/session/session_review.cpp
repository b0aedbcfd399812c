#include "session/session_review.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <cmath>

#include "dsp/clock_skew.h"
#include "dsp/line_reproduction.h"
#include "json/analysis_json.h"
#include "json/noise_json.h"

namespace rb::session {
namespace {

StreamInfo pickStream(const SessionReader& reader, const QString& name, StreamRole role) {
  const auto s = name.isEmpty() ? reader.streamByRole(role) : reader.stream(name);
  if (!s)
    throw SessionError(reader.path().toStdString() + ": no " +
                       (name.isEmpty() ? roleName(role).toStdString() + " stream"
                                       : "stream named '" + name.toStdString() + "'"));
  return *s;
}

NewAnalysis makeAnalysis(const SessionReader& reader, qint64 runId, DynamicParameters p,
                         const QString& reason, RunStreams streams) {
  // The budget's reference standard is the stand's calibration unless the reviewer set one; it
  // is stored with the parameters so that the result reproduces.
  if (p.analysis.referenceUncertainty_deg == 0.0)
    p.analysis.referenceUncertainty_deg = reader.metadata().stand.encoderUncertainty_deg;
  // So is the sensor's noise at rest, when the session recorded one.
  if (!p.analysis.restNoise && p.sessionRestNoise) p.analysis.restNoise = restNoiseOf(reader);
  const dsp::RecordAnalysis analysis = analyzeRun(reader, runId, p, &streams);
  NewAnalysis a;
  a.runId = runId;
  a.kind = QStringLiteral("dynamic");
  if (auto latest = reader.latestAnalysis(runId, a.kind, SessionReader::Part::WithoutResult))
    a.parentId = latest->id;
  a.reason = reason;
  a.referenceStream = streams.reference;
  a.deviceStream = streams.device;
  a.parameters = parametersToJson(p);
  a.result = json::analysisToJson(analysis.result, true);
  return a;
}

}  // namespace

QJsonObject parametersToJson(const DynamicParameters& p) {
  QJsonObject align{{"gap_factor", p.align.gapFactor}};
  if (p.align.rateHz) align["rate_hz"] = *p.align.rateHz;
  QJsonObject j{{"align", align}, {"analysis", json::optionsToJson(p.analysis)}, {"span", p.span}};
  if (p.steadyUntil_s > 0.0) j["steady_until_s"] = p.steadyUntil_s;
  return j;
}

DynamicParameters parametersFromJson(const QJsonObject& j) {
  DynamicParameters p;
  const QJsonObject align = j["align"].toObject();
  p.align.gapFactor = align["gap_factor"].toDouble(p.align.gapFactor);
  if (align.contains("rate_hz")) p.align.rateHz = align["rate_hz"].toDouble();
  p.analysis = json::optionsFromJson(j["analysis"].toObject());
  p.span = j["span"].toString(QStringLiteral("run"));  // stored before the steady span existed
  if (p.span != "steady" && p.span != "run")
    throw SessionError("analysis parameters: span must be \"steady\" or \"run\", not \"" +
                       p.span.toStdString() + "\"");
  p.steadyUntil_s = j["steady_until_s"].toDouble(0.0);
  return p;
}

TimeWindow analysedWindow(const RunInfo& run, const QString& span) {
  const double end = std::isfinite(run.end_s) ? run.end_s : INFINITY;
  // Only the program's timing is needed: an imported run's program may be partial.
  const double duration = run.program["duration_s"].toDouble(NAN);
  const double ramp = run.program["ramp_s"].toDouble(NAN);
  if (span == "run" || !(ramp >= 0.0) || !(duration > 2.0 * ramp)) return {run.start_s, end};
  const double from = run.start_s + ramp;
  const double to = run.start_s + duration - ramp;
  // An interrupted run keeps what it has of its steady part.
  return {from, std::min(to, end)};
}

TimeWindow analysedWindow(const RunInfo& run, const DynamicParameters& p) {
  TimeWindow w = analysedWindow(run, p.span);
  if (p.span == "steady" && p.steadyUntil_s > 0.0)
    w.end_s = std::min(w.end_s, w.start_s + p.steadyUntil_s);
  return w;
}

std::vector<TimeWindow> restWindows(const std::vector<RunInfo>& runs, const RunInfo& run) {
  double before = -INFINITY, after = INFINITY;
  for (const auto& other : runs) {
    if (other.id == run.id) continue;
    const double end = std::isfinite(other.end_s) ? other.end_s : INFINITY;
    if (end <= run.start_s) before = std::max(before, end);
    if (other.start_s >= run.end_s) after = std::min(after, other.start_s);
  }
  std::vector<TimeWindow> windows{{before, run.start_s}};
  if (std::isfinite(run.end_s)) windows.push_back({run.end_s, after});
  return windows;
}

namespace {

// The static offset at rest around the run, nullopt when the stand never rested long enough.
std::optional<dsp::StaticOffset> restOffsetAround(const SessionReader& reader, const RunInfo& run,
                                                  qint64 ref, qint64 dev,
                                                  const dsp::AnalysisOptions& analysis) {
  std::optional<dsp::StaticOffset> best;
  for (const auto& w : restWindows(reader.runs(), run)) {
    auto offset = dsp::restOffsetOf(reader.readStream(ref, w), reader.readStream(dev, w), analysis);
    if (offset && (!best || offset->samples > best->samples)) best = offset;
  }
  return best;
}

// The relative RMS error of the motion's spectrum against the target: the stand's reproduction
// of its program's lines over the whole steady part (measured on the reference), and the
// program's own band error against the target as it was made (fidelity.band_error_db_max, a
// bound: uniform within it). nullopt for a run without a multisine, or when the analysed steady
// window (an adaptive stop's whole periods, say) does not hold whole cycles of every line.
// analysed: the reference over that window when the analysis reads it anyway (span "steady").
std::optional<double> reproductionError(const SessionReader& reader, const RunInfo& run,
                                        const DynamicParameters& parameters, qint64 ref,
                                        const dsp::TimedSeries* analysed) {
  const QJsonArray harmonics = run.program["harmonics"].toArray();
  DynamicParameters steadyPart = parameters;
  steadyPart.span = QStringLiteral("steady");
  const TimeWindow steady = analysedWindow(run, steadyPart);
  const double length = steady.end_s - steady.start_s;
  if (harmonics.isEmpty() || !std::isfinite(length)) return {};
  std::vector<dsp::Line> lines;
  for (const auto& h : harmonics) {
    const dsp::Line line{h.toObject()["frequency_hz"].toDouble(),
                         h.toObject()["amplitude_deg"].toDouble()};
    const double cycles = line.frequency_hz * length;
    if (!(cycles >= 1.0) || std::fabs(cycles - std::round(cycles)) > 0.01) return {};
    lines.push_back(line);
  }
  const auto stand = dsp::lineReproductionError(
      analysed ? *analysed : reader.readStream(ref, steady), steady.start_s, lines);
  if (!stand) return {};
  const double db = run.program["fidelity"].toObject()["band_error_db_max"].toDouble(0.0);
  const double program = (std::pow(10.0, std::fabs(db) / 10.0) - 1.0) / std::sqrt(3.0);
  return std::hypot(*stand, program);
}

}  // namespace

std::optional<dsp::RestNoise> restNoiseOf(const SessionReader& reader) {
  const auto rest = reader.lastRun(RunKind::Rest);
  if (!rest) return std::nullopt;
  const auto noise = reader.latestAnalysis(rest->id, QStringLiteral("noise"));
  if (!noise) return std::nullopt;
  return json::restNoiseFromStability(noise->result);
}

dsp::RecordAnalysis analyzeRun(const SessionReader& reader, qint64 runId,
                               const DynamicParameters& parameters, RunStreams* streams) {
  const auto run = reader.run(runId);
  if (!run) throw SessionError(reader.path().toStdString() + ": no run " + std::to_string(runId));
  const RunStreams wanted = streams ? *streams : RunStreams{};
  const StreamInfo ref = pickStream(reader, wanted.reference, StreamRole::Reference);
  const StreamInfo dev = pickStream(reader, wanted.device, StreamRole::Device);
  const TimeWindow window = analysedWindow(*run, parameters);
  if (streams) *streams = {ref.spec.name, dev.spec.name};
  auto rest = restOffsetAround(reader, *run, ref.id, dev.id, parameters.analysis);
  auto reference = reader.readStream(ref.id, window);
  auto device = reader.readStream(dev.id, window);
  dsp::AnalysisOptions analysis = parameters.analysis;
  if (!analysis.restNoise && parameters.sessionRestNoise) analysis.restNoise = restNoiseOf(reader);
  if (!analysis.targetReproduction)
    analysis.targetReproduction = reproductionError(
        reader, *run, parameters, ref.id, parameters.span == "steady" ? &reference : nullptr);
  // No timing uncertainty given: each stream's clock line, from its stamps' residuals.
  if (analysis.timeUncertainty_s == 0.0)
    analysis.timeUncertainty_s = dsp::streamsTimingUncertainty(reference, device);
  return dsp::analyzeRecords(std::move(reference), std::move(device), parameters.align, analysis,
                             std::move(rest));
}

AnalysisRecord reanalyze(const QString& path, qint64 runId, const DynamicParameters& parameters,
                         const QString& actor, const QString& reason, RunStreams streams) {
  // Refused before any work; openForAppend refuses a writer that starts in between too.
  if (LiveLock::isHeld(path))
    throw SessionError(LiveLock::liveMessage(path, LiveLock::Operation::Reanalyse).toStdString());
  NewAnalysis analysis;
  {
    const SessionReader reader(path);
    analysis = makeAnalysis(reader, runId, parameters, reason, streams);
  }
  return storeAnalysis(path, analysis, actor);
}

AnalysisRecord storeAnalysis(const QString& path, const NewAnalysis& analysis,
                             const QString& actor) {
  if (LiveLock::isHeld(path))
    throw SessionError(LiveLock::liveMessage(path, LiveLock::Operation::Reanalyse).toStdString());
  qint64 id = 0;
  {
    WriterOptions options;
    options.actor = actor;
    auto writer = SessionWriter::openForAppend(path, options);
    id = writer->storeAnalysis(analysis);
    writer->close();
    if (writer->failed())
      throw SessionError(path.toStdString() + ": " + writer->failure().toStdString());
  }
  return *SessionReader(path).analysis(id);
}

}  // namespace rb::session
