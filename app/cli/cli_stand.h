#pragma once
// The stand run that `predict` and `validate` estimate the sensor from: two CSV records, or a run
// of a session (its analysed window, its streams, the session's linearity table), and the
// operating conditions they predict for.
#include <QString>
#include <optional>
#include <string>

#include "command_line.h"
#include "dsp/resample.h"
#include "program/linearity.h"
#include "program/service_prediction.h"
#include "session/session_prediction.h"

namespace rb::cli {

using StandRun = session::StandRun;  // session/session_prediction.h

// --reference/--device (with --reference-column/--device-column) on one grid.
StandRun standFromFiles(const CommandLine& cl);
// Run `runId` of the session (default: its last dynamic run), over the window its latest dynamic
// analysis used; the session's latest linearity table. Throws CliError naming the session.
StandRun standFromSession(const QString& path, std::optional<qint64> runId);
// The stand's H and noise; the message names the run when it is unusable.
program::StandResponse responseOf(const StandRun& run);

// The condition named on the command line: --field, --spectrum or --model (exactly one).
using Condition = session::Condition;
Condition conditionFrom(const CommandLine& cl);
// A field record as a condition (its periodogram, duration and Welch peak period).
Condition fieldCondition(const std::string& path, const std::string& column,
                         const std::string& timeColumn);

}  // namespace rb::cli
