#pragma once
// A sensor's noise at rest as JSON: the shape `rollbench-cli allan --json` prints and a session
// stores as a rest run's "noise" analysis (docs/cli.md, docs/session-format.md):
//   {"input": {"file", "column", "samples"}, "deviation", "data", "rate_hz", "unit", "tau_s",
//    "sigma", "n", "alpha", "edf", "noise_id", "ci68": {"confidence", "lower", "upper"},
//    "noise": {"model", "white_noise", "bias_instability", "random_walk", "minimum_deviation",
//              "points_fitted"}}
#include <QJsonObject>
#include <QString>
#include <optional>
#include <string>

#include "dsp/uncertainty_budget.h"
#include "noise/stability.h"

namespace rb::json {

struct StabilityInput {
  std::string file, column;  // where the record came from
  double rate_hz = 1.0;
  QString unit = QStringLiteral("deg");
};

QJsonObject stabilityToJson(const noise::StabilityResult& result,
                            const noise::StabilityOptions& options, const StabilityInput& input);

// The budget's view of a stored noise result (dsp::RestNoise): its deviations and fitted model.
// nullopt unless it is an Allan deviation (oadev or adev) of frequency-like data in degrees, the
// only one the budget's drift component is defined on.
std::optional<dsp::RestNoise> restNoiseFromStability(const QJsonObject& result);

}  // namespace rb::json
