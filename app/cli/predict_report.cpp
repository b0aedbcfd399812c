#include "predict_report.h"

#include <QJsonArray>
#include <cstdio>

#include "dsp/error.h"
#include "json/uncertainty_json.h"
#include "session/session_reader.h"
#include "session/session_review.h"

namespace rb::cli {

QJsonObject standJson(const StandRun& stand, const program::StandResponse& s) {
  return {{"source", QString::fromStdString(stand.source)},
          {"run", stand.runId},
          {"duration_s", s.duration_s},
          {"sample_rate_hz", s.sampleRate_hz},
          {"segments", static_cast<qint64>(s.segments)},
          {"resolution_hz", s.step_hz},
          {"coherent_bins", static_cast<qint64>(s.coherentBins())},
          {"band_hz", QJsonArray{s.band.low_hz, s.band.high_hz}},
          {"noise_variance_deg2", s.noiseVariance_deg2},
          {"noise_variance_u_deg2", s.noiseVarianceU_deg2}};
}

void printStand(const StandRun& stand, const program::StandResponse& s) {
  std::printf("Stand      %s: %.1f s at %.4g Hz, %zu Welch segments (%.4g Hz)\n",
              stand.source.c_str(), s.duration_s, s.sampleRate_hz, s.segments, s.step_hz);
  std::printf("H(f)       coherent over %.4g-%.4g Hz (%zu bins); noise %.5f deg RMS\n",
              s.band.low_hz, s.band.high_hz, s.coherentBins(), std::sqrt(s.noiseVariance_deg2));
}

void printPrediction(const PredictionReport& r) {
  const auto& p = r.prediction;
  std::printf("Condition  %s %s: roll %.4f deg RMS, peak period %.2f s\n",
              qPrintable(r.conditionKind), qPrintable(r.conditionSource), p.rollRms_deg,
              p.rollPeakPeriod_s);
  std::printf("Predicted  sigma %.4f deg (motion %.4f, noise %.4f), U(95 %%) %.4f deg (k %.2f)\n",
              p.predictedRms_deg, p.motion_deg, p.noise_deg, p.uncertainty.expanded_deg,
              p.uncertainty.coverageFactor);
  for (const auto& c : p.uncertainty.budget)
    std::printf("  %-28s %c  u %.5f deg  (nu %.0f)\n", c.source.c_str(), c.type, c.u_deg, c.dof);
  std::printf("Uncovered  %.2f %% of the roll variance outside %.4g-%.4g Hz (%.4f deg RMS)\n",
              100.0 * p.uncoveredShare, p.band.low_hz, p.band.high_hz, p.uncoveredRms_deg);
  for (const auto& n : p.notes) std::printf("Note       %s\n", n.c_str());
}

std::vector<SeaStateRow> seaStateTable(const program::StandResponse& response,
                                       const SeaStateGrid& g) {
  std::vector<SeaStateRow> rows;
  for (int hs = 1; hs <= 6; ++hs)
    for (int tp = 6; tp <= 14; ++tp) {
      const program::SeaSpectrum sea({g.model, double(hs), double(tp), g.gamma});
      const program::ConditionSpectrum c{program::rollSpectrum(sea, g.roll, 1.0, 0.0005), 0.0, 0.0};
      rows.push_back({double(hs), double(tp), program::predictInService(response, c)});
    }
  return rows;
}

QJsonObject seaStatesJson(const SeaStateGrid& g, const std::vector<SeaStateRow>& rows) {
  QJsonArray a;
  for (const auto& r : rows)
    a.append(QJsonObject{{"hs_m", r.hs_m},
                         {"tp_s", r.tp_s},
                         {"predicted_error_rms_deg", r.prediction.predictedRms_deg},
                         {"expanded_deg", r.prediction.uncertainty.expanded_deg},
                         {"roll_rms_deg", r.prediction.rollRms_deg},
                         {"uncovered_share", r.prediction.uncoveredShare}});
  return {{"model", g.model == program::SeaModel::Jonswap ? "jonswap" : "pm"},
          {"gamma", g.gamma},
          {"roll_period_s", g.roll.naturalPeriod_s},
          {"roll_damping", g.roll.dampingRatio},
          {"rows", a}};
}

void printSeaStates(const SeaStateGrid& g, const std::vector<SeaStateRow>& rows) {
  std::printf("\nPredicted sigma (deg) by sea state, %s, roll period %.3g s, damping %.3g\n",
              g.model == program::SeaModel::Jonswap ? "JONSWAP" : "Pierson-Moskowitz",
              g.roll.naturalPeriod_s, g.roll.dampingRatio);
  std::printf("Hs \\ Tp");
  for (int tp = 6; tp <= 14; ++tp) std::printf(" %7d s", tp);
  std::printf("\n");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i % 9 == 0) std::printf("%5.0f m", rows[i].hs_m);
    std::printf(" %8.4f%c", rows[i].prediction.predictedRms_deg,
                rows[i].prediction.uncoveredShare > 0.1 ? '*' : ' ');
    if (i % 9 == 8) std::printf("\n");
  }
  std::printf(
      "* more than 10 %% of that sea state's roll variance lies outside the band the stand run "
      "covered (not in the prediction)\n");
}

namespace {

struct RunSigma {
  double sigma = 0.0, expanded = 0.0;
};

RunSigma runSigma(const session::SessionReader& reader, qint64 run) {
  if (const auto a = reader.latestAnalysis(run, "dynamic"))
    return {a->result["error_rms_deg"].toDouble(),
            a->result["uncertainty"].toObject()["expanded_deg"].toDouble()};
  const auto r = session::analyzeRun(reader, run, {}).result;
  return {r.errorRms_deg, r.uncertainty.expanded_deg};
}

// What the stand reproduced in the replay run: its reference angle over the analysed window.
Condition replayCondition(const session::SessionReader& reader, qint64 runId) {
  const auto run = reader.run(runId);
  if (!run) throw CliError(reader.path().toStdString() + ": no run " + std::to_string(runId));
  session::DynamicParameters parameters;
  if (const auto a = reader.latestAnalysis(runId, "dynamic"))
    parameters = session::parametersFromJson(a->parameters);
  const auto ref = reader.streamByRole(session::StreamRole::Reference);
  if (!ref) throw CliError(reader.path().toStdString() + ": no reference stream");
  Condition c;
  c.kind = "field";
  c.source = QString("%1 run %2 (the stand's reproduction)").arg(reader.path()).arg(runId);
  c.spectrum = program::recordCondition(
      reader.readStream(ref->id, session::analysedWindow(*run, parameters)));
  return c;
}

}  // namespace

Validation validateSession(const QString& path, qint64 multisineRun, qint64 replayRun,
                           const std::optional<Condition>& field) {
  Validation v;
  v.multisineRun = multisineRun;
  v.replayRun = replayRun;
  const StandRun stand = standFromSession(path, multisineRun);
  const auto response = responseOf(stand);
  Condition condition;
  {
    const session::SessionReader reader(path);
    if (!reader.run(replayRun))
      throw CliError(path.toStdString() + ": no run " + std::to_string(replayRun));
    const RunSigma m = runSigma(reader, multisineRun), r = runSigma(reader, replayRun);
    v.multisine_deg = m.sigma, v.multisineU_deg = m.expanded;
    v.replay_deg = r.sigma, v.replayU_deg = r.expanded;
    try {
      condition = field ? *field : replayCondition(reader, replayRun);
    } catch (const rb::Error& e) {
      throw CliError(path.toStdString() + " run " + std::to_string(replayRun) + ": " + e.what());
    }
  }
  v.prediction = makePredictionReport(response, condition, stand.linearity);
  const auto& p = v.prediction.prediction;
  const double pu = p.uncertainty.expanded_deg;
  v.enMultisineReplay =
      program::normalisedError(v.multisine_deg, v.multisineU_deg, v.replay_deg, v.replayU_deg);
  v.enPredictionReplay =
      program::normalisedError(p.predictedRms_deg, pu, v.replay_deg, v.replayU_deg);
  v.enPredictionMultisine =
      program::normalisedError(p.predictedRms_deg, pu, v.multisine_deg, v.multisineU_deg);
  return v;
}

QJsonObject validationJson(const Validation& v) {
  const auto& p = v.prediction.prediction;
  return {{"multisine", QJsonObject{{"run", v.multisineRun},
                                    {"error_rms_deg", v.multisine_deg},
                                    {"expanded_deg", v.multisineU_deg}}},
          {"replay", QJsonObject{{"run", v.replayRun},
                                 {"error_rms_deg", v.replay_deg},
                                 {"expanded_deg", v.replayU_deg}}},
          {"prediction", predictionJson(v.prediction)},
          {"predicted_error_rms_deg", p.predictedRms_deg},
          {"e_n", QJsonObject{{"multisine_replay", v.enMultisineReplay},
                              {"prediction_replay", v.enPredictionReplay},
                              {"prediction_multisine", v.enPredictionMultisine}}}};
}

void storeValidation(const QString& path, const Validation& v, const QString& actor) {
  session::NewAnalysis a;
  a.runId = v.replayRun;
  a.kind = QStringLiteral("validation");
  a.reason = QStringLiteral("the stand against the field: multisine run %1, field replay run %2")
                 .arg(v.multisineRun)
                 .arg(v.replayRun);
  a.referenceStream = QStringLiteral("stand");
  a.deviceStream = QStringLiteral("sensor");
  a.parameters = QJsonObject{{"multisine_run", v.multisineRun},
                             {"replay_run", v.replayRun},
                             {"condition", v.prediction.conditionSource}};
  a.result = validationJson(v);
  session::storeAnalysis(path, a, actor);
}

void printValidation(const Validation& v) {
  const auto& p = v.prediction.prediction;
  std::printf("Multisine  run %lld: sigma %.4f deg, U %.4f deg\n",
              static_cast<long long>(v.multisineRun), v.multisine_deg, v.multisineU_deg);
  std::printf("Replay     run %lld: sigma %.4f deg, U %.4f deg\n",
              static_cast<long long>(v.replayRun), v.replay_deg, v.replayU_deg);
  std::printf("Predicted  from the multisine's H: sigma %.4f deg, U %.4f deg (%s)\n",
              p.predictedRms_deg, p.uncertainty.expanded_deg,
              qPrintable(v.prediction.conditionSource));
  std::printf(
      "E_n        multisine-replay %.2f, prediction-replay %.2f, prediction-multisine %.2f\n",
      v.enMultisineReplay, v.enPredictionReplay, v.enPredictionMultisine);
  for (const auto& n : p.notes) std::printf("Note       %s\n", n.c_str());
}

}  // namespace rb::cli
