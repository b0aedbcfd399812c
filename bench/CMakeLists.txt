# Benchmarks (Google Benchmark). Speed targets are met here, never asserted in tests.
find_package(benchmark REQUIRED)

# rollbench_add_bench(NAME SOURCES a.cpp ... LIBS lib ...): the executable bench_NAME.
function(rollbench_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(bench_${name} ${B_SOURCES})
  target_link_libraries(bench_${name} PRIVATE ${B_LIBS} benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE ROLLBENCH_TEST_DATA="${ROLLBENCH_TEST_DATA}")
  rollbench_apply_warnings(bench_${name})
endfunction()

# The dynamic-error engine and CSV import against bare FFTs and scipy (see bench/README.md).
rollbench_add_bench(analysis
  SOURCES bench_main.cpp bench_analysis.cpp bench_csv.cpp roll_signals.cpp csv_text.cpp
  LIBS rollbench_dsp rollbench_io)

# Program synthesis and prediction (issue 3: 60 harmonics over 15 min under 50 ms).
rollbench_add_bench(synthesis SOURCES bench_synthesis.cpp LIBS rollbench_program)

# Hardware ingest: 2 x 1 kHz over pseudo-terminals (CPU share, highest rate without loss).
rollbench_add_bench(ingest SOURCES bench_ingest.cpp LIBS rollbench_hardware)

# The lab's archive on PostgreSQL (issue 18): push/pull throughput, list latency among 10^5
# sessions, database size per session; starts its own throwaway cluster.
rollbench_add_bench(archive SOURCES bench_archive.cpp LIBS rollbench_archive rollbench_session)
target_include_directories(bench_archive PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
