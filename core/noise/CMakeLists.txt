# rollbench_noise: a sensor's noise at rest (Allan and related deviations, noise identification,
# confidence intervals, the IEEE 952 model). Plain C++20 + Eigen; no Qt.
add_library(rollbench_noise STATIC
  deviations.cpp
  edf.cpp
  noise_id.cpp
  stability.cpp
)
target_include_directories(rollbench_noise PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(rollbench_noise PUBLIC rollbench_dsp Eigen3::Eigen)
rollbench_apply_warnings(rollbench_noise)
