#pragma once
// Plain signal containers shared by the whole numerical core.
#include <cstddef>
#include <vector>

namespace rb::dsp {

// Samples at arbitrary, strictly increasing times (seconds on one clock).
struct TimedSeries {
  std::vector<double> time_s;
  std::vector<double> value;
  std::size_t size() const { return value.size(); }
};

// Samples on a uniform grid: t_k = start_s + k / rate_hz.
struct UniformSeries {
  double start_s = 0.0;
  double rate_hz = 1.0;
  std::vector<double> value;
  std::size_t size() const { return value.size(); }
  double duration_s() const { return static_cast<double>(value.size()) / rate_hz; }
};

// A frequency band [low_hz, high_hz].
struct Band {
  double low_hz = 0.0;
  double high_hz = 0.0;
};

}  // namespace rb::dsp
