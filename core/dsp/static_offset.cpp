#include "dsp/static_offset.h"

#include "dsp/statistics.h"

#include <algorithm>
#include <cmath>

namespace rb::dsp {
namespace {

void keepSpan(std::vector<RestSpan>& spans, double from, double to, const RestOptions& o) {
  if (!(to - from >= o.minDuration_s)) return;
  spans.push_back({from, from + 0.25 * (to - from), to});
}

// The reference at t by linear interpolation; i the index of the last sample at or before t.
double referenceAt(const TimedSeries& r, std::size_t& i, double t) {
  while (i + 1 < r.size() && r.time_s[i + 1] <= t) ++i;
  if (i + 1 >= r.size() || r.time_s[i] > t) return r.value[i];
  const double w = (t - r.time_s[i]) / (r.time_s[i + 1] - r.time_s[i]);
  return r.value[i] + w * (r.value[i + 1] - r.value[i]);
}

// Errors of the device samples inside the spans.
std::vector<double> restErrors(const TimedSeries& reference, const TimedSeries& device,
                               const std::vector<RestSpan>& spans) {
  std::vector<double> e;
  std::size_t r = 0, span = 0;
  for (std::size_t k = 0; k < device.size() && span < spans.size(); ++k) {
    const double t = device.time_s[k];
    while (span < spans.size() && t > spans[span].to_s) ++span;
    if (span == spans.size() || t < spans[span].from_s) continue;
    e.push_back(device.value[k] - referenceAt(reference, r, t));
  }
  return e;
}

}  // namespace

std::vector<RestSpan> findRestSpans(const TimedSeries& reference, const RestOptions& o) {
  std::vector<RestSpan> spans;
  if (reference.size() < 2) return spans;
  std::size_t start = 0;
  for (std::size_t i = 1; i < reference.size(); ++i) {
    if (std::fabs(reference.value[i] - reference.value[start]) <= o.tolerance_deg) continue;
    keepSpan(spans, reference.time_s[start], reference.time_s[i - 1], o);
    start = i;
  }
  keepSpan(spans, reference.time_s[start], reference.time_s.back(), o);
  return spans;
}

std::optional<StaticOffset> measureStaticOffset(const TimedSeries& reference,
                                                const TimedSeries& device, const RestOptions& o) {
  const auto spans = findRestSpans(reference, o);
  std::vector<double> e = restErrors(reference, device, spans);
  if (e.size() < 8) return std::nullopt;
  const double n = static_cast<double>(e.size());
  double mean = 0.0;
  for (double v : e) mean += v / n;
  for (double& v : e) v -= mean;
  const EffectiveCount c = ar1EffectiveCount(e, 0.99);
  StaticOffset out;
  out.offset_deg = mean;
  out.uncertainty_deg = std::sqrt(c.sumSquares / std::max(1.0, n - 1.0) / c.count);
  for (const auto& s : spans) out.duration_s += s.to_s - s.from_s;
  out.samples = e.size();
  out.spans = spans;
  return out;
}

}  // namespace rb::dsp
