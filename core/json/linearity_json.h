#pragma once
// The linearity stage as JSON. The table's shape is a contract read by sessions, protocols and
// the GUI: {"tolerance", "points": [{"period_s", "amplitude_deg", "gain", "phase_deg",
// "residual_deg", "thd", "pass", "amplitude_reference_deg", "amplitude_device_deg"}],
// "gain_mean", "gain_std", "pass"}.
#include <QJsonObject>
#include <string>

#include "program/linearity.h"

namespace rb::json {

QJsonObject linearityPointToJson(const program::LinearityPoint& point);
QJsonObject linearityTableToJson(const program::LinearityTable& table);
// Throws rb::Error naming `source` and the field.
program::LinearityTable linearityTableFromJson(const QJsonObject& json,
                                               const std::string& source = "linearity");

// One harmonic run (`rollbench-cli linearity --json`): gain, phase_deg, amplitude_reference_deg,
// amplitude_device_deg, residual_deg, and also period_s, thd, pass, tolerance.
QJsonObject linearityResultToJson(const program::LinearityPoint& point, double tolerance);

}  // namespace rb::json
