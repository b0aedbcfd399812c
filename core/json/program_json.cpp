#include "json/program_json.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <cmath>

#include "dsp/error.h"
#include "json/json_fields.h"
#include "program/program_eval.h"

namespace rb::json {
namespace {

QJsonObject fidelityToJson(const program::Fidelity& f) {
  QJsonArray warnings;
  for (const auto& w : f.warnings) warnings.append(QString::fromStdString(w));
  return {{"band_error_db_max", f.bandErrorDbMax},
          {"crest_factor", f.crestFactor},
          {"peak_angle_deg", f.peakAngle_deg},
          {"peak_rate_dps", f.peakRate_dps},
          {"peak_acc_dps2", f.peakAcc_dps2},
          {"scaled", f.scaled},
          {"warnings", warnings}};
}

program::StandLimits limitsFromJson(const Fields& in) {
  program::StandLimits l;
  l.maxAngle_deg = in.positive("max_angle_deg");
  l.maxRate_dps = in.positive("max_rate_dps");
  l.maxAcc_dps2 = in.positive("max_acc_dps2");
  l.minFrequency_hz = in.nonNegative("min_frequency_hz");
  l.maxFrequency_hz = in.positive("max_frequency_hz");
  if (!(l.maxFrequency_hz > l.minFrequency_hz))
    in.fail("max_frequency_hz", "must exceed min_frequency_hz");
  return l;
}

program::Fidelity fidelityFromJson(const Fields& in) {
  program::Fidelity f;
  f.bandErrorDbMax = in.nonNegative("band_error_db_max");
  f.crestFactor = in.nonNegative("crest_factor");
  f.peakAngle_deg = in.nonNegative("peak_angle_deg");
  f.peakRate_dps = in.nonNegative("peak_rate_dps");
  f.peakAcc_dps2 = in.nonNegative("peak_acc_dps2");
  f.scaled = in.boolean("scaled");
  for (const auto& w : in.array("warnings")) f.warnings.push_back(w.toString().toStdString());
  return f;
}

QJsonObject phasesToJson(const program::PhaseChoice& c) {
  QJsonObject o{{"method", QString::fromStdString(c.method)}};
  if (c.seed) o["seed"] = static_cast<double>(*c.seed);
  return o;
}

program::PhaseChoice phasesFromJson(const Fields& in) {
  program::PhaseChoice c;
  c.method = in.text("method");
  if (in.has("seed")) {
    const double seed = in.nonNegative("seed");
    if (seed != std::floor(seed) || seed >= 9007199254740992.0)
      in.fail("seed", "must be a whole number below 2^53");
    c.seed = static_cast<std::uint64_t>(seed);
  }
  return c;
}

void readMotion(const Fields& in, program::StandProgram& p) {
  const bool hasHarmonics = in.has("harmonics"), hasWaveform = in.has("waveform");
  if (hasHarmonics == hasWaveform)
    in.fail("harmonics", "a program holds either harmonics or a waveform");
  if (hasWaveform) {
    const Fields w = in.object("waveform");
    program::Waveform wave{w.positive("rate_hz"), {}};
    const QJsonArray samples = w.array("angle_deg");
    if (samples.size() < 2) w.fail("angle_deg", "needs at least 2 samples");
    for (qsizetype i = 0; i < samples.size(); ++i)
      wave.angle_deg.push_back(w.element(samples, i, "angle_deg"));
    p.waveform = std::move(wave);
    return;
  }
  const QJsonArray list = in.array("harmonics");
  if (list.isEmpty()) in.fail("harmonics", "is empty");
  for (qsizetype i = 0; i < list.size(); ++i) {
    const Fields h = in.item(list, i, "harmonics");
    p.harmonics.push_back(
        {h.positive("frequency_hz"), h.nonNegative("amplitude_deg"), h.number("phase_rad")});
  }
}

void checkAgainstLimits(const program::StandProgram& p, const std::string& source) {
  const auto peaks = program::programPeaks(p);
  const auto use = program::limitUse(peaks, p.limits);
  if (use.worst() > 1.0 + 1e-9)
    throw Error(source + ": the program exceeds its own limits (peaks " +
                std::to_string(peaks.angle_deg) + " deg, " + std::to_string(peaks.rate_dps) +
                " deg/s, " + std::to_string(peaks.acc_dps2) + " deg/s^2)");
  for (const auto& h : p.harmonics)
    if (h.frequency_hz > p.limits.maxFrequency_hz || h.frequency_hz < p.limits.minFrequency_hz)
      throw Error(source + ": a harmonic at " + std::to_string(h.frequency_hz) +
                  " Hz lies outside the limits' frequency band");
}

}  // namespace

QJsonObject limitsToJson(const program::StandLimits& l) {
  return {{"max_angle_deg", l.maxAngle_deg},
          {"max_rate_dps", l.maxRate_dps},
          {"max_acc_dps2", l.maxAcc_dps2},
          {"min_frequency_hz", l.minFrequency_hz},
          {"max_frequency_hz", l.maxFrequency_hz}};
}

QJsonObject programToJson(const program::StandProgram& p) {
  QJsonObject o{{"format", kProgramFormat},
                {"version", kProgramFormatVersion},
                {"description", QString::fromStdString(p.description)},
                {"duration_s", p.duration_s},
                {"ramp_s", p.ramp_s},
                {"limits", limitsToJson(p.limits)},
                {"fidelity", fidelityToJson(p.fidelity)}};
  if (p.waveform) {
    QJsonArray samples;
    for (double v : p.waveform->angle_deg) samples.append(v);
    o["waveform"] = QJsonObject{{"rate_hz", p.waveform->rate_hz}, {"angle_deg", samples}};
  } else {
    QJsonArray list;
    for (const auto& h : p.harmonics)
      list.append(QJsonObject{{"frequency_hz", h.frequency_hz},
                              {"amplitude_deg", h.amplitude_deg},
                              {"phase_rad", h.phase_rad}});
    o["harmonics"] = list;
    if (!p.phases.method.empty()) o["phases"] = phasesToJson(p.phases);
  }
  return o;
}

program::StandProgram programFromJson(const QJsonObject& json, const std::string& source) {
  const Fields in(json, source);
  if (in.text("format") != kProgramFormat)
    in.fail("format", std::string("must be \"") + kProgramFormat + "\"");
  const double version = in.number("version");
  if (version != 1.0)
    in.fail("version", "version " + std::to_string(version) + " is not supported (1 is)");
  program::StandProgram p;
  p.description = in.has("description") ? in.text("description") : std::string();
  p.duration_s = in.positive("duration_s");
  p.ramp_s = in.nonNegative("ramp_s");
  if (!(2.0 * p.ramp_s < p.duration_s))
    in.fail("ramp_s", "two ramps must be shorter than duration_s");
  p.limits = limitsFromJson(in.object("limits"));
  if (in.has("fidelity")) p.fidelity = fidelityFromJson(in.object("fidelity"));
  readMotion(in, p);
  if (in.has("phases")) p.phases = phasesFromJson(in.object("phases"));
  checkAgainstLimits(p, source);
  return p;
}

void saveProgramFile(const program::StandProgram& p, const QString& path) {
  QSaveFile file(path);  // the file appears complete or not at all
  if (!file.open(QIODevice::WriteOnly))
    throw Error(path.toStdString() + ": cannot write (" + file.errorString().toStdString() + ")");
  const QByteArray text = QJsonDocument(programToJson(p)).toJson(QJsonDocument::Indented);
  if (file.write(text) != text.size() || !file.commit())
    throw Error(path.toStdString() + ": write failed (" + file.errorString().toStdString() + ")");
}

program::StandProgram loadProgramFile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw Error(path.toStdString() + ": cannot read (" + file.errorString().toStdString() + ")");
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
  if (error.error != QJsonParseError::NoError)
    throw Error(path.toStdString() + ": not JSON at offset " + std::to_string(error.offset) + " (" +
                error.errorString().toStdString() + ")");
  if (!doc.isObject()) throw Error(path.toStdString() + ": the document is not a JSON object");
  return programFromJson(doc.object(), path.toStdString());
}

QJsonObject synthesisReportToJson(const program::SynthesisResult& r) {
  QJsonObject o = fidelityToJson(r.program.fidelity);
  o["harmonics"] = static_cast<qint64>(r.program.harmonics.size());
  o["duration_s"] = r.program.duration_s;
  o["ramp_s"] = r.program.ramp_s;
  o["rms_deg"] = r.prediction.rms_deg;
  QJsonArray bands;
  for (const auto& b : r.prediction.bands)
    bands.append(QJsonObject{{"low_hz", b.low_hz},
                             {"high_hz", b.high_hz},
                             {"target_deg2", b.target_deg2},
                             {"predicted_deg2", b.predicted_deg2},
                             {"error_db", b.error_db}});
  o["bands"] = bands;
  if (!r.program.phases.method.empty()) o["phases"] = phasesToJson(r.program.phases);
  return o;
}

}  // namespace rb::json
