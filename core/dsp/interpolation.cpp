#include "dsp/interpolation.h"

#include <cmath>
#include <numbers>

#include "dsp/error.h"

namespace rb::dsp {
namespace {

// Kaiser's design rules for 90 dB (ripple 3e-5) with a transition from 0.8 fc to 1.2 fc:
// beta = 0.1102 (A - 8.7), span = (A - 8) / (2.285 * 2 pi * 0.4 fc) seconds.
constexpr double kAttenuationDb = 90.0;
constexpr double kBeta = 0.1102 * (kAttenuationDb - 8.7);
constexpr double kTransition = 0.4;  // of fc
// 16384 points per half-width keep the table's linear interpolation below 1e-6 of h(0).
constexpr std::size_t kTableSize = 16384;

double besselI0(double x) {
  double sum = 1.0, term = 1.0;
  for (int k = 1; k < 200; ++k) {
    term *= (x / (2.0 * k)) * (x / (2.0 * k));
    sum += term;
    if (term < sum * 1e-17) break;
  }
  return sum;
}

double sinc(double x) {
  if (std::fabs(x) < 1e-12) return 1.0;
  const double px = std::numbers::pi * x;
  return std::sin(px) / px;
}

}  // namespace

BandLimitedInterpolator::BandLimitedInterpolator(double cutoff_hz) : cutoff_(cutoff_hz) {
  if (!(cutoff_hz > 0) || !std::isfinite(cutoff_hz))
    throw Error("BandLimitedInterpolator(): cutoff must be positive and finite");
  const double span =
      (kAttenuationDb - 8.0) / (2.285 * 2.0 * std::numbers::pi * kTransition * cutoff_hz);
  halfWidth_ = 0.5 * span;
  table_.resize(kTableSize + 2);
  const double i0Beta = besselI0(kBeta);
  for (std::size_t i = 0; i <= kTableSize; ++i) {
    const double u = static_cast<double>(i) / kTableSize;
    const double w = besselI0(kBeta * std::sqrt(std::max(0.0, 1.0 - u * u))) / i0Beta;
    table_[i] = sinc(2.0 * cutoff_hz * u * halfWidth_) * w;
  }
  table_[kTableSize + 1] = 0.0;
}

double BandLimitedInterpolator::kernel(double tau) const {
  const double u = std::fabs(tau) / halfWidth_ * kTableSize;
  const auto i = static_cast<std::size_t>(u);
  if (i >= kTableSize) return 0.0;
  const double frac = u - static_cast<double>(i);
  return table_[i] + frac * (table_[i + 1] - table_[i]);
}

double BandLimitedInterpolator::at(const TimedSeries& r, double t, std::size_t& hint) const {
  const std::size_t n = r.size();
  const double from = t - halfWidth_, to = t + halfWidth_;
  if (hint >= n) hint = n - 1;
  while (hint > 0 && r.time_s[hint] > from) --hint;
  while (hint < n && r.time_s[hint] <= from) ++hint;
  double sum = 0.0, weights = 0.0;
  for (std::size_t i = hint; i < n && r.time_s[i] < to; ++i) {
    const double h = kernel(t - r.time_s[i]);
    sum += h * r.value[i];
    weights += h;
  }
  if (!(weights > 0)) throw Error("BandLimitedInterpolator::at(): no samples around the time");
  return sum / weights;
}

}  // namespace rb::dsp
