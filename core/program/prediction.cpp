// The prediction report of a program: its periodogram against the target per band, its peaks and
// crest factor; and the comparison of peaks with the stand's limits.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "dsp/error.h"
#include "dsp/fft.h"
#include "program/synthesis.h"
#include "program/synthesis_internal.h"

namespace rb::program {
namespace {

// One-sided periodogram of n samples at rate fs: G_m = 2 |X_m|^2 / (fs n), DC and Nyquist single.
dsp::Spectrum periodogram(std::span<const double> x, double fs) {
  const std::size_t n = x.size();
  dsp::RealFft fft(n);
  std::vector<dsp::Complex> spectrum;
  fft.forward(x, spectrum);
  dsp::Spectrum s;
  s.frequency_hz.resize(spectrum.size());
  s.density.resize(spectrum.size());
  for (std::size_t m = 0; m < spectrum.size(); ++m) {
    const bool single = m == 0 || (n % 2 == 0 && m == n / 2);
    s.frequency_hz[m] = static_cast<double>(m) * fs / static_cast<double>(n);
    s.density[m] = (single ? 1.0 : 2.0) * std::norm(spectrum[m]) / (fs * static_cast<double>(n));
  }
  return s;
}

// Sum of G df over the bins with edges_lo <= f < edges_hi (the top band closed).
std::vector<double> bandSums(const dsp::Spectrum& s, const std::vector<double>& edges) {
  std::vector<double> sums(edges.size() - 1, 0.0);
  const double df = s.step_hz();
  for (std::size_t m = 0; m < s.density.size(); ++m) {
    const double f = s.frequency_hz[m];
    if (f < edges.front() || f > edges.back()) continue;
    auto g =
        static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), f) - edges.begin());
    g = std::min(g, edges.size() - 1) - 1;
    sums[g] += s.density[m] * df;
  }
  return sums;
}

// The steady part as a program of its own: no ramps, time shifted by the ramp in.
StandProgram steadyProgram(const StandProgram& p) {
  if (p.waveform) return p;
  StandProgram s = p;
  s.ramp_s = 0.0;
  s.duration_s = steadyPeriod(p);
  for (auto& h : s.harmonics) h.phase_rad += 2.0 * std::numbers::pi * h.frequency_hz * p.ramp_s;
  return s;
}

double steadyCrest(const StandProgram& p, const SampledMotion& motion) {
  if (!p.waveform) return crestFactor(p.harmonics, steadyPeriod(p));
  const auto& x = p.waveform->angle_deg;
  if (x.empty()) return 0.0;
  const double ms =
      std::inner_product(x.begin(), x.end(), x.begin(), 0.0) / static_cast<double>(x.size());
  return ms > 0.0 ? peaksOf(motion).angle_deg / std::sqrt(ms) : 0.0;
}

}  // namespace

double steadyPeriod(const StandProgram& p) {
  return p.duration_s - 2.0 * p.ramp_s;
}

double LimitUse::worst() const {
  return std::max({angle, rate, acc});
}

void validateLimits(const StandLimits& l) {
  if (!(l.maxAngle_deg > 0.0) || !(l.maxRate_dps > 0.0) || !(l.maxAcc_dps2 > 0.0))
    throw Error(
        "validateLimits(): the stand's angle, rate and acceleration limits must be positive");
  if (!(l.minFrequency_hz >= 0.0) || !(l.maxFrequency_hz > l.minFrequency_hz))
    throw Error("validateLimits(): the stand's band must satisfy 0 <= min < max frequency");
}

LimitUse limitUse(const MotionPeaks& p, const StandLimits& l) {
  return {p.angle_deg / l.maxAngle_deg, p.rate_dps / l.maxRate_dps, p.acc_dps2 / l.maxAcc_dps2};
}

double crestFactor(const std::vector<Harmonic>& harmonics, double period_s) {
  double power = 0.0;
  for (const auto& h : harmonics) power += 0.5 * h.amplitude_deg * h.amplitude_deg;
  if (!(power > 0.0)) return 0.0;
  return detail::steadyPeak(harmonics, period_s, 0) / std::sqrt(power);
}

Prediction predictProgram(const StandProgram& program, const dsp::Spectrum& target,
                          const std::vector<double>& edges) {
  if (edges.size() < 2) throw Error("predictProgram(): need at least one band");
  if (!(program.duration_s > 0.0)) throw Error("predictProgram(): the program has no duration");
  if (!(steadyPeriod(program) > 0.0))
    throw Error("predictProgram(): the ramps leave no steady part");
  const SampledMotion motion = sampleMotion(program, checkRate(program));
  Prediction out;
  out.peaks = programPeaks(program);
  const StandProgram steady = steadyProgram(program);
  const auto n = dsp::fastFftLength(
      static_cast<std::size_t>(std::ceil(steady.duration_s * checkRate(steady))));
  const double fs = static_cast<double>(n) / steady.duration_s;
  const std::vector<double> angle = sampleAngle(steady, fs);
  const std::span<const double> record(angle.data(), std::min(n, angle.size()));
  out.spectrum = periodogram(record, fs);
  out.rms_deg = std::sqrt(std::inner_product(record.begin(), record.end(), record.begin(), 0.0) /
                          static_cast<double>(record.size()));
  out.crestFactor = steadyCrest(program, motion);
  const auto predicted = bandSums(out.spectrum, edges);
  double targetTotal = 0.0;
  for (std::size_t g = 0; g + 1 < edges.size(); ++g)
    targetTotal += detail::targetVariance(target, edges[g], edges[g + 1]);
  for (std::size_t g = 0; g + 1 < edges.size(); ++g) {
    BandComparison b{edges[g], edges[g + 1], detail::targetVariance(target, edges[g], edges[g + 1]),
                     predicted[g], 0.0};
    // Bands with (next to) no target variance carry no harmonic and have no level to match;
    // a band the program misses entirely shows as -120 dB.
    if (b.target_deg2 > 1e-9 * targetTotal) {
      b.error_db =
          10.0 * std::log10(std::max(b.predicted_deg2, 1e-12 * b.target_deg2) / b.target_deg2);
      out.bandErrorDbMax = std::max(out.bandErrorDbMax, std::abs(b.error_db));
    }
    out.bands.push_back(b);
  }
  return out;
}

}  // namespace rb::program
