// rollbench-cli: the headless front end. Scripts and QA depend on its forms and JSON keys.
// `analyze` is built in; for every other command this process becomes rollbench-cli-commands
// (commands_main.cpp) with the same arguments, so `analyze` links QtCore and the engine only.
#include <unistd.h>

#include <QCoreApplication>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>

#include "cli_dispatch.h"
#include "command_line.h"
#include "commands.h"
#include "version/version.h"

namespace {

struct Command {
  const char* name;
  const char* summary;
  rb::cli::CommandFn run;  // nullptr: in rollbench-cli-commands
};

const Command kCommands[] = {
    {"allan", "noise of a sensor at rest: Allan deviations, noise types, IEEE 952 model", nullptr},
    {"analyze", "dynamic error of a device record against a reference record", rb::cli::runAnalyze},
    {"archive", "the lab's archive on PostgreSQL: init, push, list, pull, trend, approve", nullptr},
    {"demo", "a complete simulated test: session and signed protocol", nullptr},
    {"devices", "list the serial ports", nullptr},
    {"decode", "decode a sensor log (TSS1, NMEA, ASCII) to CSV", nullptr},
    {"record", "run a test: the stand's program and the sensor, into a session", nullptr},
    {"spectrum", "roll spectrum of a field record: PSD, amplitude spectrum, periods", nullptr},
    {"synthesize", "a stand program from a record or a sea model, within the stand's limits",
     nullptr},
    {"linearity", "gain and phase of a harmonic run, reference vs device (stage 1)", nullptr},
    {"predict", "the error in service: a stand run's H for a field record, a PSD or a sea state",
     nullptr},
    {"validate", "the stand against the field: multisine, field replay and prediction, E_n",
     nullptr},
    {"session", "QA review of a session: info, verify, export, reanalyze, import, compare",
     nullptr},
    {"profile", "a type-test profile's criteria from a recorded session (imo-msc363)", nullptr},
    {"protocol", "the test protocol PDF of a session (ISO/IEC 17025), optionally signed", nullptr},
    {"verify", "verify the embedded signature of a protocol PDF", nullptr},
};

void printUsage() {
  std::printf(
      "usage: rollbench-cli COMMAND [OPTIONS]   (rollbench-cli COMMAND --help for its "
      "options)\n\n");
  for (const auto& c : kCommands) std::printf("  %-12s %s\n", c.name, c.summary);
  std::printf("\n  --version    print the version\n");
}

// Beside this executable (the build tree), else where it is installed relative to it.
std::string commandsPath() {
  char self[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  std::string dir = n > 0 ? std::string(self, static_cast<std::size_t>(n)) : std::string(".");
  const auto slash = dir.find_last_of('/');
  dir.resize(slash == std::string::npos ? 0 : slash);
  const std::string beside = dir + "/" ROLLBENCH_CLI_COMMANDS;
  if (::access(beside.c_str(), X_OK) == 0) return beside;
  return dir + "/" ROLLBENCH_CLI_COMMANDS_FROM_BIN "/" ROLLBENCH_CLI_COMMANDS;
}

// Only returns when the executable cannot be run.
int runInCommandsExecutable(char** argv) {
  const std::string path = commandsPath();
  ::execv(path.c_str(), argv);
  std::fprintf(stderr, "rollbench-cli: cannot run %s for '%s' (%s)\n", path.c_str(), argv[1],
               std::strerror(errno));
  return rb::cli::kBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  rb::cli::tuneHeapForLongRecords();
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    printUsage();
    return argc < 2 ? rb::cli::kBadInput : rb::cli::kOk;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("rollbench-cli %s (git %s)\n", rb::kVersion, rb::kGitHash);
    return rb::cli::kOk;
  }
  for (const auto& command : kCommands) {
    if (std::strcmp(argv[1], command.name) != 0) continue;
    if (!command.run) return runInCommandsExecutable(argv);
    return rb::cli::dispatchCommand(command.run, rb::cli::coreApplication, argc, argv);
  }
  std::fprintf(stderr, "rollbench-cli: unknown command '%s'\n", argv[1]);
  printUsage();
  return rb::cli::kBadInput;
}
