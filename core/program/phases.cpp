// Phases of a multisine: random, Schroeder's low-crest formula, and iterative clipping
// (Van der Ouderaa, Schoukens, Renneboog, IEEE Trans. Instrum. Meas. 37(2), 1988).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "dsp/fft.h"
#include "program/synthesis_internal.h"

namespace rb::program::detail {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kClipLevel = 0.8;  // clip at 80 % of the current peak each pass

struct Grid {
  std::size_t n = 0;             // samples over one period
  std::vector<std::size_t> bin;  // the line of each harmonic
  bool onGrid = true;
};

Grid gridOf(const std::vector<Harmonic>& harmonics, double period) {
  Grid g;
  std::size_t top = 1;
  for (const auto& h : harmonics) {
    const double m = h.frequency_hz * period;
    g.onGrid = g.onGrid && std::abs(m - std::round(m)) < 1e-6 && m >= 0.5;
    g.bin.push_back(static_cast<std::size_t>(std::llround(m)));
    top = std::max(top, g.bin.back());
  }
  g.n = dsp::fastFftLength(std::max<std::size_t>(256, 16 * top));
  return g;
}

// The derivative of `order` of the multisine over one period, by one inverse FFT.
void synthesize(const std::vector<Harmonic>& h, const Grid& g, int order, dsp::RealFft& fft,
                std::vector<double>& x) {
  std::vector<dsp::Complex> spectrum(g.n / 2 + 1, {0.0, 0.0});
  for (std::size_t k = 0; k < h.size(); ++k) {
    const double scale = 0.5 * h[k].amplitude_deg * std::pow(kTwoPi * h[k].frequency_hz, order);
    spectrum[g.bin[k]] += std::polar(scale, h[k].phase_rad + (order - 1) * std::numbers::pi / 2);
  }
  fft.inverse(spectrum, x);
}

double peakOf(const std::vector<double>& x) {
  double p = 0.0;
  for (double v : x) p = std::max(p, std::abs(v));
  return p;
}

// Off-grid harmonics: direct evaluation at 16 samples per period of the highest frequency.
double directPeak(const std::vector<Harmonic>& h, double period, int order) {
  double fMax = 0.0;
  for (const auto& c : h) fMax = std::max(fMax, c.frequency_hz);
  const auto n = static_cast<std::size_t>(std::ceil(16.0 * fMax * period)) + 16;
  double peak = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = period * static_cast<double>(i) / static_cast<double>(n);
    double v = 0.0;
    for (const auto& c : h) {
      const double w = kTwoPi * c.frequency_hz;
      v += c.amplitude_deg * std::pow(w, order) *
           std::sin(w * t + c.phase_rad + order * std::numbers::pi / 2);
    }
    peak = std::max(peak, std::abs(v));
  }
  return peak;
}

}  // namespace

void randomPhases(std::vector<Harmonic>& harmonics, std::uint64_t seed) {
  std::mt19937_64 rng(seed);  // the engine's sequence is fixed by the standard: reproducible
  for (auto& h : harmonics) h.phase_rad = kTwoPi * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

void schroederPhases(std::vector<Harmonic>& harmonics) {
  double power = 0.0;
  for (const auto& h : harmonics) power += h.amplitude_deg * h.amplitude_deg;
  if (!(power > 0.0)) return;
  // phi_k = -2 pi sum_{l<k} (k - l) p_l, with p_l the power share of harmonic l.
  double sumShares = 0.0, sumWeighted = 0.0;
  for (std::size_t k = 0; k < harmonics.size(); ++k) {
    const double phase = -kTwoPi * (static_cast<double>(k) * sumShares - sumWeighted);
    harmonics[k].phase_rad = std::remainder(phase, kTwoPi);
    const double p = harmonics[k].amplitude_deg * harmonics[k].amplitude_deg / power;
    sumShares += p;
    sumWeighted += static_cast<double>(k) * p;
  }
}

double steadyPeak(const std::vector<Harmonic>& harmonics, double period, int order) {
  if (harmonics.empty()) return 0.0;
  const Grid g = gridOf(harmonics, period);
  if (!g.onGrid) return directPeak(harmonics, period, order);
  dsp::RealFft fft(g.n);
  std::vector<double> x;
  synthesize(harmonics, g, order, fft, x);
  return peakOf(x);
}

void clipPhases(std::vector<Harmonic>& harmonics, double period, int order,
                std::size_t iterations) {
  if (harmonics.empty() || iterations == 0) return;
  const Grid g = gridOf(harmonics, period);
  if (!g.onGrid) return;
  dsp::RealFft fft(g.n);
  std::vector<double> x;
  std::vector<dsp::Complex> spectrum;
  std::vector<Harmonic> best = harmonics;
  double bestPeak = HUGE_VAL;
  for (std::size_t pass = 0; pass <= iterations; ++pass) {
    synthesize(harmonics, g, order, fft, x);
    const double peak = peakOf(x);
    if (peak < bestPeak) {
      bestPeak = peak;
      best = harmonics;
    }
    if (pass == iterations || !(peak > 0.0)) break;
    const double level = kClipLevel * peak;
    for (auto& v : x) v = std::clamp(v, -level, level);
    fft.forward(x, spectrum);
    for (std::size_t k = 0; k < harmonics.size(); ++k)
      harmonics[k].phase_rad =
          std::remainder(std::arg(spectrum[g.bin[k]]) - (order - 1) * std::numbers::pi / 2, kTwoPi);
  }
  harmonics = std::move(best);
}

}  // namespace rb::program::detail
