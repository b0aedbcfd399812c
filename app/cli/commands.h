#pragma once
// The subcommands of rollbench-cli. Each takes the words after its name and returns an exit code
// (command_line.h); each lives in its own cmd_*.cpp.
#include <QStringList>

namespace rb::cli {

int runAnalyze(const QStringList& args);

}  // namespace rb::cli
