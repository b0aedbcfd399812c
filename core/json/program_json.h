#pragma once
// Stand programs as JSON: the program file of docs/program-format.md, read by the stand drivers,
// the GUI and the CLI. Loading checks everything a stand relies on and refuses a program that
// exceeds its own limits; errors name the file and the field ("prog.json: harmonics[3].
// frequency_hz: must be positive").
#include <QJsonObject>
#include <QString>
#include <string>

#include "program/stand_program.h"
#include "program/synthesis.h"

namespace rb::json {

inline constexpr const char* kProgramFormat = "rollbench-program";
inline constexpr int kProgramFormatVersion = 1;

QJsonObject limitsToJson(const program::StandLimits& limits);
QJsonObject programToJson(const program::StandProgram& program);
// source names the document in messages. Throws rb::Error.
program::StandProgram programFromJson(const QJsonObject& json,
                                      const std::string& source = "program");

// Throws rb::Error naming the file when it cannot be written or read, or is not a valid program.
void saveProgramFile(const program::StandProgram& program, const QString& path);
program::StandProgram loadProgramFile(const QString& path);

// The synthesis report (`rollbench-cli synthesize --json` keys): harmonics (the count),
// crest_factor, peak_angle_deg, peak_rate_dps, peak_acc_dps2, band_error_db_max, scaled,
// warnings, and bands [{low_hz, high_hz, target_deg2, predicted_deg2, error_db}].
QJsonObject synthesisReportToJson(const program::SynthesisResult& result);

}  // namespace rb::json
