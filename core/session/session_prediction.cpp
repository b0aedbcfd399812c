#include "session/session_prediction.h"

#include <QJsonArray>
#include <cmath>
#include <cstdio>

#include "dsp/error.h"
#include "json/linearity_json.h"
#include "json/uncertainty_json.h"
#include "session/session_review.h"

namespace rb::session {
namespace {

std::optional<program::LinearityTable> latestLinearity(const SessionReader& reader) {
  std::optional<program::LinearityTable> table;
  for (const auto& a : reader.analyses())
    if (a.kind == "linearity")
      table = json::linearityTableFromJson(
          a.result, reader.path().toStdString() + " analysis " + std::to_string(a.id));
  return table;
}

QJsonArray strings(const std::vector<std::string>& v) {
  QJsonArray a;
  for (const auto& s : v) a.append(QString::fromStdString(s));
  return a;
}

std::string caveatNote(const program::LinearityCaveat& c, double sigma) {
  char text[400];
  std::snprintf(text, sizeof text,
                "the linearity table shows K changing with amplitude beyond its uncertainty "
                "(at %.3g s: K spread %.4f, E_n %.1f): the linear prediction is approximate, "
                "by up to about %.3f deg (K spread x roll RMS; %.0f %% of the predicted sigma)",
                c.period_s, c.gainSpread, c.normalisedSpread, c.effect_deg,
                sigma > 0 ? 100.0 * c.effect_deg / sigma : 0.0);
  return text;
}

QJsonValue optionalNumber(const std::optional<double>& v) {
  return v ? QJsonValue(*v) : QJsonValue();
}

}  // namespace

StandRun standRunOf(const SessionReader& reader, std::optional<qint64> runId) {
  const std::string path = reader.path().toStdString();
  const auto last = reader.lastRun(RunKind::Dynamic);
  const qint64 id = runId ? *runId : last ? last->id : 0;
  const auto run = reader.run(id);
  if (!run)
    throw SessionError(path + ": no run " + std::to_string(id) +
                       (runId ? "" : " (the session has no dynamic run; name one with --run)"));
  DynamicParameters parameters;
  if (const auto a = reader.latestAnalysis(id, "dynamic"))
    parameters = parametersFromJson(a->parameters);
  const auto ref = reader.streamByRole(StreamRole::Reference);
  const auto dev = reader.streamByRole(StreamRole::Device);
  if (!ref || !dev) throw SessionError(path + ": no reference or no device stream");
  const auto window = analysedWindow(*run, parameters);
  StandRun out;
  out.runId = id;
  out.source = path + " run " + std::to_string(id);
  try {
    out.aligned = dsp::alignRecords(reader.readStream(ref->id, window),
                                    reader.readStream(dev->id, window), parameters.align);
  } catch (const rb::Error& e) {
    throw SessionError(out.source + ": " + e.what());
  }
  out.linearity = latestLinearity(reader);
  return out;
}

program::StandResponse standResponseOf(const StandRun& run) {
  try {
    const auto& a = run.aligned;
    return program::estimateStandResponse(a.reference.value, a.device.value, a.reference.rate_hz,
                                          a.valid);
  } catch (const rb::Error& e) {
    throw rb::Error(run.source + ": " + e.what());
  }
}

bool validLeverArm(double height_m) {
  return std::isfinite(height_m) && std::fabs(height_m) <= kMaxLeverArm_m;
}

LeverArms leverArmsOf(const SessionMetadata& m) {
  return {m.standLeverArm_m, m.shipLeverArm_m};
}

bool applyLeverArms(program::StandResponse& response, const LeverArms& arms,
                    const std::string& source) {
  if (!arms.both()) return false;
  if (!validLeverArm(*arms.stand_m) || !validLeverArm(*arms.ship_m))
    throw rb::Error(source + ": the lever arms are heights in m, within +-100");
  try {
    program::moveLeverArm(response, *arms.stand_m, *arms.ship_m);
  } catch (const rb::Error& e) {
    throw rb::Error(source + ": " + e.what());
  }
  return true;
}

PredictionReport makePredictionReport(const program::StandResponse& response,
                                      const Condition& condition,
                                      const std::optional<program::LinearityTable>& linearity) {
  PredictionReport r;
  r.prediction = program::predictInService(response, condition.spectrum);
  r.conditionKind = condition.kind;
  r.conditionSource = condition.source;
  r.conditionDuration_s = condition.spectrum.duration_s;
  if (linearity) {
    r.linearity = program::linearityCaveat(*linearity, r.prediction.rollRms_deg);
    if (r.linearity && r.linearity->amplitudeDependent)
      r.prediction.notes.push_back(caveatNote(*r.linearity, r.prediction.predictedRms_deg));
  }
  return r;
}

QJsonObject predictionJson(const PredictionReport& r) {
  const auto& p = r.prediction;
  QJsonObject o{{"predicted_error_rms_deg", p.predictedRms_deg},
                {"uncertainty", json::budgetToJson(p.uncertainty)},
                {"motion_deg", p.motion_deg},
                {"noise_deg", p.noise_deg},
                {"uncovered_share", p.uncoveredShare},
                {"uncovered_rms_deg", p.uncoveredRms_deg},
                {"covered_band_hz", QJsonArray{p.band.low_hz, p.band.high_hz}},
                {"roll_rms_deg", p.rollRms_deg},
                {"roll_peak_period_s", p.rollPeakPeriod_s},
                {"condition", QJsonObject{{"kind", r.conditionKind},
                                          {"source", r.conditionSource},
                                          {"duration_s", r.conditionDuration_s}}},
                {"notes", strings(p.notes)}};
  if (r.linearity)
    o["linearity"] = QJsonObject{{"amplitude_dependent", r.linearity->amplitudeDependent},
                                 {"period_s", r.linearity->period_s},
                                 {"gain_spread", r.linearity->gainSpread},
                                 {"normalised_spread", r.linearity->normalisedSpread},
                                 {"effect_deg", r.linearity->effect_deg}};
  else
    o["linearity"] = QJsonValue::Null;
  return o;
}

SessionPrediction predictForSession(const QString& path, std::optional<qint64> run,
                                    const Condition& condition) {
  const SessionReader reader(path);
  const StandRun stand = standRunOf(reader, run);
  SessionPrediction p;
  p.run = stand.runId;
  const auto dynamic = reader.latestAnalysis(stand.runId, "dynamic");
  if (!dynamic)
    throw SessionError(stand.source + ": no dynamic analysis (sigma on the stand) to compare with");
  p.stand_deg = dynamic->result["error_rms_deg"].toDouble();
  p.standU_deg = dynamic->result["uncertainty"].toObject()["expanded_deg"].toDouble();
  program::StandResponse response = standResponseOf(stand);
  p.leverArms = leverArmsOf(reader.metadata());
  p.leverArmsApplied = applyLeverArms(response, p.leverArms, stand.source);
  try {
    p.report = makePredictionReport(response, condition, stand.linearity);
  } catch (const rb::Error& e) {
    throw rb::Error(condition.source.toStdString() + ": " + e.what());
  }
  p.enStandPrediction =
      program::normalisedError(p.stand_deg, p.standU_deg, p.report.prediction.predictedRms_deg,
                               p.report.prediction.uncertainty.expanded_deg);
  return p;
}

void setFieldTrial(SessionPrediction& p, std::optional<double> sigma_deg) {
  p.fieldTrial_deg = sigma_deg;
  p.enPredictionField.reset();
  p.enStandField.reset();
  if (!sigma_deg) return;
  const auto& pred = p.report.prediction;
  p.enPredictionField = program::normalisedError(pred.predictedRms_deg,
                                                 pred.uncertainty.expanded_deg, *sigma_deg, 0.0);
  p.enStandField = program::normalisedError(p.stand_deg, p.standU_deg, *sigma_deg, 0.0);
}

QJsonObject sessionPredictionJson(const SessionPrediction& p) {
  return {
      {"stand",
       QJsonObject{{"run", p.run}, {"error_rms_deg", p.stand_deg}, {"expanded_deg", p.standU_deg}}},
      {"prediction", predictionJson(p.report)},
      {"predicted_error_rms_deg", p.report.prediction.predictedRms_deg},
      {"field_trial", p.fieldTrial_deg
                          ? QJsonValue(QJsonObject{{"error_rms_deg", *p.fieldTrial_deg},
                                                   {"expanded_deg", QJsonValue()}})
                          : QJsonValue()},
      {"lever_arm", QJsonObject{{"stand_m", optionalNumber(p.leverArms.stand_m)},
                                {"ship_m", optionalNumber(p.leverArms.ship_m)},
                                {"applied", p.leverArmsApplied}}},
      {"e_n", QJsonObject{{"stand_prediction", p.enStandPrediction},
                          {"prediction_field", optionalNumber(p.enPredictionField)},
                          {"stand_field", optionalNumber(p.enStandField)}}}};
}

AnalysisRecord storePrediction(const QString& path, const SessionPrediction& p,
                               const QString& actor) {
  NewAnalysis a;
  a.runId = p.run;
  a.kind = QStringLiteral("prediction");
  a.reason = QStringLiteral("the error in service predicted for %1").arg(p.report.conditionSource);
  a.referenceStream = QStringLiteral("stand");
  a.deviceStream = QStringLiteral("sensor");
  a.parameters = QJsonObject{{"run", p.run},
                             {"condition", p.report.conditionSource},
                             {"condition_kind", p.report.conditionKind}};
  a.result = sessionPredictionJson(p);
  return storeAnalysis(path, a, actor);
}

}  // namespace rb::session
