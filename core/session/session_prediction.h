#pragma once
// The error in service predicted from a session's dynamic run (program/service_prediction.h), as
// `rollbench-cli predict --session`, `validate` and the wizard's results page compute it: the run's
// aligned reference and device over the window its latest dynamic analysis used, the session's
// latest linearity table, its lever arms (metadata), and the JSON the CLI prints and the session
// stores. One code path, so the GUI, the CLI and the protocol show the same figures.
#include <QJsonObject>
#include <QString>
#include <optional>
#include <string>

#include "dsp/resample.h"
#include "program/linearity.h"
#include "program/service_prediction.h"
#include "session/session_reader.h"

namespace rb::session {

// A stand run: two records on one grid (from files or a session's run).
struct StandRun {
  dsp::AlignedPair aligned;
  std::string source;  // the files, or "SESSION run N"
  qint64 runId = 0;    // 0 for files
  std::optional<program::LinearityTable> linearity;
};

// Run `runId` of the session (default: its last dynamic run). Throws SessionError naming the
// session and the run.
StandRun standRunOf(const SessionReader& reader, std::optional<qint64> runId);
// The stand's H and noise; throws rb::Error naming the run when it is unusable.
program::StandResponse standResponseOf(const StandRun& run);

// The sensor's height above the roll axis on the stand and on the ship (m); absent = not given.
struct LeverArms {
  std::optional<double> stand_m, ship_m;
  bool both() const { return stand_m && ship_m; }
};
inline constexpr double kMaxLeverArm_m = 100.0;
// Both finite and within +-kMaxLeverArm_m (the CLI's and the wizard's check).
bool validLeverArm(double height_m);
LeverArms leverArmsOf(const SessionMetadata& metadata);
// H moved from the stand's mounting to the ship's when both are given; returns whether it was.
bool applyLeverArms(program::StandResponse& response, const LeverArms& arms,
                    const std::string& source);

// An operating condition: a field record, a roll PSD or a sea model.
struct Condition {
  program::ConditionSpectrum spectrum;
  QString kind;    // "field", "spectrum", "model"
  QString source;  // the file, or the model's parameters
};

struct PredictionReport {
  program::ServicePrediction prediction;
  std::optional<program::LinearityCaveat> linearity;
  QString conditionKind, conditionSource;
  double conditionDuration_s = 0.0;
};

// Throws rb::Error from the prediction. The linearity caveat becomes a note when it applies.
PredictionReport makePredictionReport(const program::StandResponse& response,
                                      const Condition& condition,
                                      const std::optional<program::LinearityTable>& linearity);
// predict's JSON: predicted_error_rms_deg, uncertainty, motion_deg, noise_deg, uncovered_share,
// roll_rms_deg, roll_peak_period_s, condition, notes, linearity.
QJsonObject predictionJson(const PredictionReport& report);

// The results page's comparison (the paper's): sigma on the stand (the run's latest dynamic
// analysis), sigma predicted for the condition, sigma of a sea trial when one was entered (its U
// not known: taken as 0 in E_n), and E_n between them.
struct SessionPrediction {
  qint64 run = 0;
  double stand_deg = 0.0, standU_deg = 0.0;
  PredictionReport report;
  LeverArms leverArms;
  bool leverArmsApplied = false;
  std::optional<double> fieldTrial_deg;
  double enStandPrediction = 0.0;
  std::optional<double> enPredictionField, enStandField;
};

// Reads the run (default: the last dynamic one) and its latest dynamic analysis (throws
// SessionError when there is none), predicts for `condition` with the session's lever arms.
SessionPrediction predictForSession(const QString& path, std::optional<qint64> run,
                                    const Condition& condition);
// Sets the sea trial's sigma (or clears it) and the E_n that go with it.
void setFieldTrial(SessionPrediction& p, std::optional<double> sigma_deg);

// The stored analysis of kind "prediction" on the run: {stand, prediction, field_trial,
// lever_arm, e_n} (docs/session-format.md); the protocol's 8.1 renders it.
QJsonObject sessionPredictionJson(const SessionPrediction& p);
AnalysisRecord storePrediction(const QString& path, const SessionPrediction& p,
                               const QString& actor);

}  // namespace rb::session
