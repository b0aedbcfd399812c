#pragma once
// The GUM budget as JSON (issue 11's contract, in `analyze --json`, the session's analysis, the
// protocol and the GUI):
//   "uncertainty": {"budget": [{"source", "type": "A"|"B", "u_deg", "dof"}],
//                   "combined_deg", "effective_dof", "coverage_factor", "expanded_deg"}
#include <QJsonObject>
#include <optional>

#include "dsp/uncertainty_budget.h"

namespace rb::json {

QJsonObject budgetToJson(const dsp::UncertaintyBudget& budget);
// std::nullopt when the object holds no budget (results stored before it existed).
std::optional<dsp::UncertaintyBudget> budgetFromJson(const QJsonObject& json);

}  // namespace rb::json
