#include "dsp/line_reproduction.h"

#include <cmath>
#include <numbers>

namespace rb::dsp {
namespace {

double meanOf(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// The amplitude of the record's line at f: its projections on cos and sin, sample-weighted by
// the time each sample stands for (the record need not be uniform).
double amplitudeAt(const TimedSeries& r, double from, double mean, double f) {
  const double w = 2.0 * std::numbers::pi * f;
  double c = 0.0, s = 0.0, total = 0.0;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    const double dt = r.time_s[i + 1] - r.time_s[i];
    const double phase = w * (r.time_s[i] - from), x = r.value[i] - mean;
    c += x * std::cos(phase) * dt;
    s += x * std::sin(phase) * dt;
    total += dt;
  }
  return total > 0 ? 2.0 * std::hypot(c, s) / total : 0.0;
}

}  // namespace

std::optional<double> lineReproductionError(const TimedSeries& record, double from_s,
                                            const std::vector<Line>& lines) {
  if (record.size() < 16) return std::nullopt;
  const double mean = meanOf(record.value);
  double weighted = 0.0, weights = 0.0;
  for (const auto& line : lines) {
    if (!(line.amplitude > 0)) continue;
    const double a = amplitudeAt(record, from_s, mean, line.frequency_hz);
    const double programmed = line.amplitude * line.amplitude;
    const double r = a * a / programmed - 1.0;
    weighted += programmed * r * r;
    weights += programmed;
  }
  if (!(weights > 0)) return std::nullopt;
  return std::sqrt(weighted / weights);
}

}  // namespace rb::dsp
