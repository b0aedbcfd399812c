#pragma once
// The GUM budget as JSON (issue 11's contract, in `analyze --json`, the session's analysis, the
// protocol and the GUI):
//   "uncertainty": {"budget": [{"source", "type": "A"|"B", "u_deg", "dof"}],
//                   "combined_deg", "effective_dof", "coverage_factor", "expanded_deg",
//                   "notes"?: [text]}
// "notes" says how a component was obtained when that needs saying (the sensor drift at rest
// extrapolated with the noise model); absent when there is nothing to say.
#include <QJsonObject>
#include <optional>

#include "dsp/uncertainty_budget.h"

namespace rb::json {

QJsonObject budgetToJson(const dsp::UncertaintyBudget& budget);
// std::nullopt when the object holds no budget (results stored before it existed).
std::optional<dsp::UncertaintyBudget> budgetFromJson(const QJsonObject& json);

// The sensor's noise at rest as the analysis options store it ("rest_noise"):
//   {"tau_s": [...], "sigma_deg": [...], "white": N, "bias_instability": B, "random_walk": K,
//    "record_s": T}
QJsonObject restNoiseToJson(const dsp::RestNoise& noise);
// Throws rb::Error naming the field when the arrays are missing, of different lengths or empty.
dsp::RestNoise restNoiseFromJson(const QJsonObject& json);

}  // namespace rb::json
