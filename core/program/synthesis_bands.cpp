// The band layout of synthesis: whole-cycle grid lines grouped into bands of equal width, one
// harmonic per band carrying the band's target variance.
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "dsp/error.h"
#include "program/record_spectrum.h"
#include "program/synthesis_internal.h"

namespace rb::program::detail {
namespace {

double densityAt(const dsp::Spectrum& s, double f) {
  const auto& x = s.frequency_hz;
  if (f < x.front() || f > x.back()) return 0.0;
  const auto it = std::upper_bound(x.begin(), x.end(), f);
  if (it == x.end()) return s.density.back();
  const auto j = static_cast<std::size_t>(it - x.begin());
  const double a = (f - x[j - 1]) / (x[j] - x[j - 1]);
  return s.density[j - 1] + a * (s.density[j] - s.density[j - 1]);
}

// Variance-weighted mean frequency over [lo, hi] (midpoint rule on 32 sub-intervals).
double centroid(const dsp::Spectrum& s, double lo, double hi) {
  constexpr int kSteps = 32;
  double weight = 0.0, moment = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const double f = lo + (hi - lo) * (i + 0.5) / kSteps;
    const double g = densityAt(s, f);
    weight += g;
    moment += g * f;
  }
  return weight > 0.0 ? moment / weight : 0.5 * (lo + hi);
}

}  // namespace

std::string formatText(const char* format, ...) {
  char text[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  return text;
}

double targetVariance(const dsp::Spectrum& target, double lo, double hi) {
  if (!(hi > lo)) return 0.0;
  return dsp::bandArea(target, {lo, hi});
}

BandLayout layoutBands(const dsp::Spectrum& target, const StandLimits& limits, double period,
                       std::size_t harmonics, double bandShare) {
  BandLayout out;
  const double total = dsp::totalArea(target);
  const double standLo = std::max(limits.minFrequency_hz, target.frequency_hz.front());
  const double standHi = std::min(limits.maxFrequency_hz, target.frequency_hz.back());
  const double inStand = targetVariance(target, standLo, standHi);
  if (!(inStand > 1e-6 * total))
    throw Error("synthesizeProgram(): the target's variance lies outside the stand's band");
  if (inStand < 0.99 * total)
    out.warnings.push_back(
        formatText("%.1f %%", 100.0 * (1.0 - inStand / total)) +
        " of the target's variance lies outside the stand's band and is not reproduced");
  const dsp::Band band = varianceBand(target, bandShare);
  const double lo = std::max(band.low_hz, standLo), hi = std::min(band.high_hz, standHi);
  auto mLo = static_cast<long>(std::ceil(lo * period - 1e-9));
  auto mHi = static_cast<long>(std::floor(hi * period + 1e-9));
  mLo = std::max(mLo, static_cast<long>(std::ceil(standLo * period - 1e-9)));
  mLo = std::max(mLo, 1L);
  mHi = std::min(mHi, static_cast<long>(std::floor(standHi * period + 1e-9)));
  if (mHi < mLo)
    throw Error("synthesizeProgram(): no whole-cycle frequency of a " + std::to_string(period) +
                " s steady part lies in the target's band; make the program longer");
  const auto lines = static_cast<std::size_t>(mHi - mLo + 1);
  if (lines < harmonics) {
    out.warnings.push_back(
        "only " + std::to_string(lines) + " whole-cycle frequencies lie in the band; " +
        std::to_string(harmonics) + " harmonics reduced to " + std::to_string(lines));
    harmonics = lines;
  }
  std::vector<long> first(harmonics + 1);
  for (std::size_t g = 0; g <= harmonics; ++g)
    first[g] = mLo + static_cast<long>(g * lines / harmonics);
  out.edges_hz.resize(harmonics + 1);
  for (std::size_t g = 0; g <= harmonics; ++g)
    out.edges_hz[g] = (static_cast<double>(first[g]) - 0.5) / period;
  for (std::size_t g = 0; g < harmonics; ++g) {
    const double f = centroid(target, out.edges_hz[g], out.edges_hz[g + 1]);
    const long m = std::clamp(std::lround(f * period), first[g], first[g + 1] - 1);
    out.harmonics.push_back({static_cast<double>(m) / period, 0.0, 0.0});
  }
  // The edge bands take the target's tails inside the stand's band: the total is kept.
  out.edges_hz.front() = standLo;
  out.edges_hz.back() = standHi;
  for (std::size_t g = 0; g < harmonics; ++g)
    out.harmonics[g].amplitude_deg =
        std::sqrt(2.0 * targetVariance(target, out.edges_hz[g], out.edges_hz[g + 1]));
  return out;
}

}  // namespace rb::program::detail
