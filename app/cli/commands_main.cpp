// rollbench-cli-commands: every rollbench-cli command but `analyze`. rollbench-cli executes it for
// them with its own arguments (main.cpp), so that `analyze` starts without mapping and relocating
// the ~75 shared libraries these commands need (PostgreSQL, poppler, QtGui, serial ports): ~35 ms
// of a whole 15-min analysis's 0.25 s. Run on its own it behaves as rollbench-cli does.
#include <QGuiApplication>
#include <cstdio>
#include <cstring>

#include "cli_dispatch.h"
#include "command_line.h"
#include "commands.h"

namespace {

struct Command {
  const char* name;
  rb::cli::CommandFn run;
  bool needsGui;  // draws documents (QtGui), so it gets a QGuiApplication on "offscreen"
};

const Command kCommands[] = {
    {"allan", rb::cli::runAllan, false},           {"analyze", rb::cli::runAnalyze, false},
    {"archive", rb::cli::runArchive, false},       {"demo", rb::cli::runDemo, true},
    {"devices", rb::cli::runDevices, false},       {"decode", rb::cli::runDecode, false},
    {"record", rb::cli::runRecord, false},         {"spectrum", rb::cli::runSpectrum, false},
    {"synthesize", rb::cli::runSynthesize, false}, {"linearity", rb::cli::runLinearity, false},
    {"predict", rb::cli::runPredict, false},       {"validate", rb::cli::runValidate, false},
    {"session", rb::cli::runSession, false},       {"profile", rb::cli::runProfile, false},
    {"protocol", rb::cli::runProtocol, true},      {"verify", rb::cli::runVerify, true},
};

std::unique_ptr<QCoreApplication> guiApplication(int& argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  return std::make_unique<QGuiApplication>(argc, argv);
}

}  // namespace

int main(int argc, char** argv) {
  rb::cli::tuneHeapForLongRecords();
  if (argc < 2) {
    std::fprintf(stderr, "usage: rollbench-cli COMMAND [OPTIONS] (rollbench-cli --help)\n");
    return rb::cli::kBadInput;
  }
  for (const auto& c : kCommands)
    if (std::strcmp(argv[1], c.name) == 0)
      return rb::cli::dispatchCommand(c.run, c.needsGui ? guiApplication : rb::cli::coreApplication,
                                      argc, argv);
  std::fprintf(stderr, "rollbench-cli: unknown command '%s' (rollbench-cli --help)\n", argv[1]);
  return rb::cli::kBadInput;
}
