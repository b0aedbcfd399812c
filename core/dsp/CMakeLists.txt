# rollbench_dsp: the numerical engine. Plain C++20 + FFTW + Eigen; no Qt.
add_library(rollbench_dsp STATIC
  clock_skew.cpp
  correlation.cpp
  diagnostics.cpp
  dynamic_error.cpp
  error_split.cpp
  fft.cpp
  huge_pages.cpp
  lag_window.cpp
  line_reproduction.cpp
  memory_policy.cpp
  record_analysis.cpp
  interpolation.cpp
  resample.cpp
  spectrum.cpp
  static_offset.cpp
  statistics.cpp
  transfer.cpp
  rest_drift.cpp
  uncertainty.cpp
  welch.cpp
)
target_include_directories(rollbench_dsp PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(rollbench_dsp PUBLIC PkgConfig::FFTW3 Eigen3::Eigen)
rollbench_apply_warnings(rollbench_dsp)
