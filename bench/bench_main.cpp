// bench_analysis [--export=DIR] [Google Benchmark flags]
//   --export=DIR  first writes the benchmark records and our results for scipy_reference.py.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <exception>
#include <iostream>
#include <string_view>

#include "roll_signals.h"

namespace {

// Takes --export=DIR out of argv (Google Benchmark refuses flags it does not know).
std::string takeExportDirectory(int& argc, char** argv) {
  constexpr std::string_view flag = "--export=";
  std::string directory;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.starts_with(flag))
      directory = arg.substr(flag.size());
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
  return directory;
}

}  // namespace

int main(int argc, char** argv) {
  // The heap policy rollbench and rollbench-cli run with (app/cli/main.cpp): multi-MB analysis
  // buffers stay in the heap instead of being returned to the kernel and faulted in again.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  const std::string exportDirectory = takeExportDirectory(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  if (!exportDirectory.empty()) {
    try {
      rb::bench::exportReferenceData(exportDirectory);
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return 1;
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
