#pragma once
// The device's static offset at rest, for the dynamic bias (issue 11, docs/method.md "Bias"):
// the mean error in motion minus the offset the device shows with the stand still is the part
// of its bias that the motion causes. A rest span is a stretch of at least minDuration_s over
// which the reference stays within tolerance_deg of the span's first value; its first quarter is
// left out (a lagging sensor is still settling onto the stand's angle there).
#include <cstddef>
#include <optional>
#include <vector>

#include "dsp/series.h"

namespace rb::dsp {

struct RestSpan {
  double begin_s = 0.0;  // the stand came to rest
  double from_s = 0.0;   // the device had settled: the span's first quarter later
  double to_s = 0.0;
};

struct StaticOffset {
  double offset_deg = 0.0;       // mean of e = y - x over the rest spans
  double uncertainty_deg = 0.0;  // its standard uncertainty (see measureStaticOffset)
  double duration_s = 0.0;       // rest time used
  std::size_t samples = 0;       // device samples used
  std::vector<RestSpan> spans;
};

struct RestOptions {
  double tolerance_deg = 0.02;  // a stand at rest holds within a few encoder counts
  double minDuration_s = 2.0;
};

// The rest spans of the reference, settling quarter removed, in time order.
std::vector<RestSpan> findRestSpans(const TimedSeries& reference, const RestOptions& o = {});

// The offset over the device samples inside the rest spans (the reference interpolated linearly
// there: it is still). Its uncertainty is s / sqrt(n_eff), n_eff = n (1 - r1) / (1 + r1) with r1
// the lag-1 autocorrelation of e (a sensor's noise at rest is often coloured). nullopt without a
// rest span holding at least 8 device samples.
std::optional<StaticOffset> measureStaticOffset(const TimedSeries& reference,
                                                const TimedSeries& device,
                                                const RestOptions& o = {});

}  // namespace rb::dsp
