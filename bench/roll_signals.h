#pragma once
// Deterministic test signals for the benchmarks: a multisine ship-roll reference and a sensor
// model, plus the export that lets scipy_reference.py analyse exactly the same samples.
#include <cstddef>
#include <string>
#include <vector>

namespace rb::bench {

inline constexpr double kSampleRate_hz = 1000.0;
inline constexpr std::size_t kShortRecord = 90'000;  // 90 s at 1 kHz
inline constexpr std::size_t kLongRecord = 900'000;  // 15 min at 1 kHz

struct RollPair {
  std::vector<double> reference;  // x(t): the stand's roll angle, deg
  std::vector<double> device;     // y(t): the sensor under test, deg
};

// samples : record length, >= 1; sampleRateHz : fs > 0.
// x: five roll components (3.1 s .. 21 s periods, up to 10 deg) with fixed phases.
// y: 1.5 % gain error, first-order lag of 15 ms, 0.1 deg bias, 0.03 deg white noise.
RollPair makeRollPair(std::size_t samples, double sampleRateHz);

// Writes roll_<N>.f64 (N doubles of x, then N of y, native byte order) and ours_<N>.txt
// ("samples maxLag fftLength variance_deg2 rms_deg", from analyzeDynamicError) for both record
// lengths into `directory`, and the whole-process pair of the long record as CSV,
// reference_<N>.csv and device_<N>.csv ("time_s,roll_deg", 3 and 6 decimals, about 18 MB each)
// for `rollbench-cli analyze` and scipy_analyze.py. Throws rb::Error when a file cannot be written.
void exportReferenceData(const std::string& directory);

}  // namespace rb::bench
