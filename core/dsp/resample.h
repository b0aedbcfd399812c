#pragma once
// Bringing a reference and a device record onto one time base without biasing their
// difference (docs/method.md, "Alignment").
//
// The pair is evaluated on the slower record's own timestamps (the device's when the rates are
// equal), so that record is used as sampled. Only the faster record is interpolated there, by
// a band-limited interpolator whose low-pass at half the slower rate is also the anti-alias
// filter of the decimation (interpolation.h): flat to 5e-5 up to 0.4 x the slower rate.
// The slower record's steps are taken as the grid's steps: its timing jitter is common to both
// values of a pair, so e = y - x is not biased by it.
//
// Gaps (a step longer than gapFactor x the median step) are never interpolated across: the grid
// keeps their length as samples marked invalid in `valid`, and the faster record is not
// evaluated within the interpolator's half-width of one of its own gaps. The engine computes
// its correlations over the valid pairs only.
//
// The grid ends the interpolator's half-width (7.1 / rate_slow seconds) inside the faster
// record's ends.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dsp/series.h"

namespace rb::dsp {

struct Gap {
  std::string record;     // "reference" or "device"
  std::size_t index = 0;  // sample after the gap
  double start_s = 0.0;
  double length_s = 0.0;
};

struct AlignOptions {
  // A uniform grid at this rate, both records interpolated; default: the slower record's
  // own timestamps.
  std::optional<double> rateHz;
  double gapFactor = 3.0;  // a step longer than gapFactor x median step is a gap
  // The device clock runs fast by this fraction (s/s): its times are corrected to
  // t - skew (t - t_mid) before alignment. See clock_skew.h.
  double deviceClockSkew = 0.0;
};

struct AlignedPair {
  UniformSeries reference;  // x(t)
  UniformSeries device;     // y(t)
  // 1 where the pair is measured, 0 inside a gap (filled linearly for display only); empty when
  // every pair is valid.
  std::vector<std::uint8_t> valid;
  std::vector<Gap> gaps;
  double referenceRateHz = 0.0;  // median rates of the inputs
  double deviceRateHz = 0.0;
  std::string gridRecord;                // "device", "reference", or "uniform" (with rateHz)
  double interpolationPassbandHz = 0.0;  // the faster record is flat to 5e-5 up to here

  std::size_t validCount() const;
};

// Throws rb::Error when a record has < 2 samples, non-increasing or non-finite time,
// the records do not overlap, or the overlap needs more than 1e8 grid samples.
AlignedPair alignRecords(const TimedSeries& reference, const TimedSeries& device,
                         const AlignOptions& options = {});

// The samples of a record with from_s <= t <= to_s (a run's steady part, say).
TimedSeries timeWindow(const TimedSeries& record, double from_s, double to_s);

// Median sample rate of a record, in Hz.
double medianRate(const TimedSeries& record);

// Linear interpolation of a record at increasing times t0 + k/rate, k < count. For display and
// program synthesis only: its sinc^2 response biases a measurement (use alignRecords).
std::vector<double> interpolateLinear(const TimedSeries& record, double t0, double rateHz,
                                      std::size_t count);

}  // namespace rb::dsp
