#pragma once
// The linearity stage as JSON. The table's shape is a contract read by sessions, protocols and
// the GUI: {"tolerance", "points": [{"period_s", "amplitude_deg", "gain", "phase_deg",
// "residual_deg", "thd", "pass", "amplitude_reference_deg", "amplitude_device_deg", "u_gain",
// "u_phase_deg", "u_dof", "decision"}], "gain_mean", "gain_std", "pass", "decision"}.
// u_gain and u_phase_deg are standard uncertainties (linearity.h), decision "pass", "fail" or
// "no statement" by guarded acceptance with U = 2 u_gain. Tables stored before them load with
// u = 0 (not known), the decisions recomputed.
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
// amplitude_device_deg, residual_deg, and also period_s, thd, pass, tolerance, u_gain,
// u_phase_deg, u_dof, decision.
QJsonObject linearityResultToJson(const program::LinearityPoint& point, double tolerance);

}  // namespace rb::json
