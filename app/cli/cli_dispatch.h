#pragma once
// One subcommand run in its own application object, shared by the two executables: rollbench-cli
// (main.cpp, `analyze` built in) and rollbench-cli-commands (commands_main.cpp, every other
// command): the words after the command's name as its arguments, its exceptions reported as
// "rollbench-cli NAME: what" with exit code kBadInput.
#include <QCoreApplication>
#include <QStringList>
#include <memory>

namespace rb::cli {

using CommandFn = int (*)(const QStringList&);
using ApplicationFactory = std::unique_ptr<QCoreApplication> (*)(int& argc, char** argv);

// argv[1] is the command's name.
int dispatchCommand(CommandFn run, ApplicationFactory makeApplication, int argc, char** argv);

std::unique_ptr<QCoreApplication> coreApplication(int& argc, char** argv);

// The heap settings of both executables, before anything is allocated (see the definition).
void tuneHeapForLongRecords();

}  // namespace rb::cli
