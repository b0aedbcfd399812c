// CSV import throughput (MB/s of file text) on a 900 000-row, six-column 1 kHz roll log.
//   BM_ParseCsv/<dialect>  parseAngleRecord() on text in memory.
//   BM_ReadCsvFile         readAngleRecord() on the seconds dialect written to a temporary file
//                          (page-cached after the first pass: file reading plus parsing).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>

#include "csv_text.h"
#include "io/csv_reader.h"

namespace rb::bench {
namespace {

constexpr std::size_t kRows = 900'000;

void reportThroughput(benchmark::State& state, std::size_t bytes, std::size_t rows) {
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["rows"] = static_cast<double>(rows);
}

void BM_ParseCsv(benchmark::State& state) {
  const auto dialect = static_cast<CsvDialect>(state.range(0));
  const std::string text = makeCsvText(dialect, kRows);
  std::size_t rows = 0;
  for (auto _ : state) {
    const auto record = io::parseAngleRecord(text, "bench.csv");
    rows = record.series.size();
    benchmark::DoNotOptimize(record.series.value.data());
  }
  reportThroughput(state, text.size(), rows);
}

void BM_ReadCsvFile(benchmark::State& state) {
  const auto path = std::filesystem::temp_directory_path() / "rollbench_bench_seconds.csv";
  const std::string text = makeCsvText(CsvDialect::Seconds, kRows);
  std::ofstream(path, std::ios::binary)
      .write(text.data(), static_cast<std::streamsize>(text.size()));
  std::size_t rows = 0;
  for (auto _ : state) {
    const auto record = io::readAngleRecord(path.string());
    rows = record.series.size();
    benchmark::DoNotOptimize(record.series.value.data());
  }
  std::filesystem::remove(path);
  reportThroughput(state, text.size(), rows);
}

BENCHMARK(BM_ParseCsv)
    ->ArgName("dialect")
    ->Arg(static_cast<std::int64_t>(CsvDialect::Seconds))
    ->Arg(static_cast<std::int64_t>(CsvDialect::IsoTime))
    ->Arg(static_cast<std::int64_t>(CsvDialect::DecimalComma))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadCsvFile)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rb::bench
