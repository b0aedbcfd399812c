#include "cli_dispatch.h"

#include <malloc.h>

#include <cstdio>
#include <exception>

#include "command_line.h"
#include "dsp/huge_pages.h"
#include "version/version.h"

namespace rb::cli {

int dispatchCommand(CommandFn run, ApplicationFactory makeApplication, int argc, char** argv) {
  QStringList args;
  for (int i = 2; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
  // The application sees no option of the command: QGuiApplication would take Qt's own
  // (`--session NAME` is X11 session management) out of the arguments.
  int appArgc = 2;
  auto app = makeApplication(appArgc, argv);
  QCoreApplication::setApplicationName("rollbench-cli");
  QCoreApplication::setApplicationVersion(rb::kVersion);
  try {
    return run(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rollbench-cli %s: %s\n", argv[1], e.what());
    return kBadInput;
  }
}

std::unique_ptr<QCoreApplication> coreApplication(int& argc, char** argv) {
  return std::make_unique<QCoreApplication>(argc, argv);
}

void tuneHeapForLongRecords() {
  // Analyses of long records allocate and free buffers of several MB; keeping them in the heap
  // instead of returning them to the kernel avoids re-faulting them on every analysis.
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  // One heap for all threads: a record parsed on a helper thread (analyze reads its two files at
  // once) is freed into the heap the analysis then allocates from, not into a separate arena.
  mallopt(M_ARENA_MAX, 1);
  // Every allocation under 32 MB, of every thread and of FFTW, from the heap, offered huge
  // pages: a 15-min record's buffers fault in as a few 2 MB pages instead of thousands of 4 kB
  // ones, whose faults (~9 us each on a virtual machine) were ~9 % of a whole `analyze`; on the
  // usual "madvise" THP setting nothing else asks for them.
  dsp::offerHeapHugePages(std::size_t{192} << 20, std::size_t{32} << 20);
}

}  // namespace rb::cli
