#pragma once
// Band-limited interpolation of a sampled record at arbitrary times, with the low-pass that
// decimation needs built in: a Kaiser-windowed sinc (Oppenheim & Schafer, Discrete-Time Signal
// Processing, 3rd ed., sec. 7.6 and 4.6).
//
//   x(t) = sum_n x_n h(t - t_n) / sum_n h(t - t_n),
//   h(tau) = sinc(2 fc tau) w_Kaiser(tau / halfWidth),   fc = cutoff_hz,
//
// over the samples within halfWidth of t. The normalisation makes constants exact on an
// irregular grid. Its response is flat to within kPassbandRipple up to passband_hz =
// 0.8 cutoff_hz and below kStopbandLevel from 1.2 cutoff_hz, for samples at least
// 2 cutoff_hz apart per second (the fast record's rate >= the target rate). Measured error
// on unit sines (tests/core/dsp/tst_interpolation.cpp): < 5e-5 of the amplitude up to the
// passband edge at any offset between the grids.
#include <cstddef>
#include <vector>

#include "dsp/series.h"

namespace rb::dsp {

inline constexpr double kPassbandRipple = 5e-5;
inline constexpr double kStopbandLevel = 1e-4;

class BandLimitedInterpolator {
 public:
  // cutoff_hz : -6 dB point of the low-pass; half the target grid's rate for decimation onto
  // that grid (or the record's own Nyquist frequency when rates are equal).
  explicit BandLimitedInterpolator(double cutoff_hz);

  double cutoffHz() const { return cutoff_; }
  double passbandHz() const { return 0.8 * cutoff_; }
  // Samples within halfWidthS() of t are used; t closer than that to an end, or to a gap, is
  // not interpolated (see `covers`).
  double halfWidthS() const { return halfWidth_; }

  // The value of `record` at time t. `hint` is the index of a sample at or before t (it is
  // advanced, so increasing times cost O(taps) each).
  double at(const TimedSeries& record, double t, std::size_t& hint) const;

 private:
  double kernel(double tau) const;

  double cutoff_;
  double halfWidth_;
  std::vector<double> table_;  // h(u halfWidth), u in [0, 1], kTableSize + 2 points
};

}  // namespace rb::dsp
