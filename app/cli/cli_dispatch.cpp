#include "cli_dispatch.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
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

namespace {

// The heap grown once by M_TOP_PAD (address space only: nothing is touched) and that stretch
// offered transparent huge pages, which on the usual "madvise" THP setting nothing else asks
// for. With the settings below every allocation under 32 MB, of every thread and of FFTW, comes
// from it: a 15-min record's buffers fault in as a few 2 MB pages instead of thousands of 4 kB
// ones, whose faults (~9 us each on a virtual machine) were ~9 % of a whole `analyze`. A heap
// that grows past the stretch, or one that cannot grow by sbrk, goes on with 4 kB pages.
void offerHeapHugePages() {
  constexpr std::size_t kStretch = std::size_t{192} << 20;
  mallopt(M_TOP_PAD, static_cast<int>(kStretch));
  char* const before = static_cast<char*>(::sbrk(0));
  // More than the top holds, so the heap grows; volatile, or the compiler drops the pair.
  void* volatile probe = std::malloc(std::size_t{1} << 20);
  std::free(probe);
  char* const after = static_cast<char*>(::sbrk(0));
  if (before != reinterpret_cast<char*>(-1) && after > before)
    dsp::adviseHugePages(before, static_cast<std::size_t>(after - before));
}

}  // namespace

void tuneHeapForLongRecords() {
  // Analyses of long records allocate and free buffers of several MB; keeping them in the heap
  // instead of returning them to the kernel avoids re-faulting them on every analysis.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  // One heap for all threads: a record parsed on a helper thread (analyze reads its two files at
  // once) is freed into the heap the analysis then allocates from, not into a separate arena.
  mallopt(M_ARENA_MAX, 1);
  offerHeapHugePages();
}

}  // namespace rb::cli
