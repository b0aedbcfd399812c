#include "session/session_review.h"

#include <QCoreApplication>
#include <QJsonArray>

#include "json/analysis_json.h"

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
  const dsp::RecordAnalysis analysis = analyzeRun(reader, runId, p, &streams);
  NewAnalysis a;
  a.runId = runId;
  a.kind = QStringLiteral("dynamic");
  if (auto latest = reader.latestAnalysis(runId, a.kind)) a.parentId = latest->id;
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
  return {{"align", align}, {"analysis", json::optionsToJson(p.analysis)}};
}

DynamicParameters parametersFromJson(const QJsonObject& j) {
  DynamicParameters p;
  const QJsonObject align = j["align"].toObject();
  p.align.gapFactor = align["gap_factor"].toDouble(p.align.gapFactor);
  if (align.contains("rate_hz")) p.align.rateHz = align["rate_hz"].toDouble();
  p.analysis = json::optionsFromJson(j["analysis"].toObject());
  return p;
}

dsp::RecordAnalysis analyzeRun(const SessionReader& reader, qint64 runId,
                               const DynamicParameters& parameters, RunStreams* streams) {
  const auto run = reader.run(runId);
  if (!run) throw SessionError(reader.path().toStdString() + ": no run " + std::to_string(runId));
  const RunStreams wanted = streams ? *streams : RunStreams{};
  const StreamInfo ref = pickStream(reader, wanted.reference, StreamRole::Reference);
  const StreamInfo dev = pickStream(reader, wanted.device, StreamRole::Device);
  const TimeWindow window{run->start_s, std::isfinite(run->end_s) ? run->end_s : INFINITY};
  if (streams) *streams = {ref.spec.name, dev.spec.name};
  return dsp::analyzeRecords(reader.readStream(ref.id, window), reader.readStream(dev.id, window),
                             parameters.align, parameters.analysis);
}

AnalysisRecord reanalyze(const QString& path, qint64 runId, const DynamicParameters& parameters,
                         const QString& actor, const QString& reason, RunStreams streams) {
  // Refused before any work; openForAppend refuses a writer that starts in between too.
  if (LiveLock::isHeld(path))
    throw SessionError(LiveLock::liveMessage(
                           path, QCoreApplication::translate("rb::session::LiveLock", "re-analyse"))
                           .toStdString());
  NewAnalysis analysis;
  {
    const SessionReader reader(path);
    analysis = makeAnalysis(reader, runId, parameters, reason, streams);
  }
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
