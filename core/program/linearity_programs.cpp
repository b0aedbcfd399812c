// The stand programs of the linearity stage: one harmonic, or all periods in one multisine.
// The multisine's tones sit on the grid of the periods' common period T_c, and no tone's 2nd or
// 3rd harmonic falls on another tone or on another tone's 2nd or 3rd harmonic: the harmonics
// of the paper's 10 s period would otherwise land on the 5 s tone (2 / 10 Hz = 1 / 5 Hz), biasing
// its K by the device's distortion and hiding it from the THD. The 5 s tone moves to 210/41 s.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "dsp/error.h"
#include "program/linearity.h"
#include "program/synthesis.h"
#include "program/synthesis_internal.h"

namespace rb::program {
namespace {

// `cycles` whole periods in the steady part, plus the ramps.
double runDuration(double period, double cycles, double ramp) {
  return period * cycles + 2.0 * ramp;
}

void refuseOutsideLimits(StandProgram& p, const StandLimits& limits) {
  fitWithinLimits(p, limits, {false, 0.0, 0.0});
}

// Harmonics 1..3 of grid index m meet those of one of the placed indices.
bool collides(long long m, const std::vector<long long>& placed) {
  for (long long other : placed)
    for (long long h = 1; h <= 3; ++h)
      for (long long g = 1; g <= 3; ++g)
        if (h * m == g * other) return true;
  return false;
}

// The nearest free index to m: m, m - 1, m + 1, m - 2, ... (never below 1). Each placed index
// excludes at most 9, so one is free within 9 x placed + 1 steps up.
long long freeIndex(long long m, const std::vector<long long>& placed) {
  const auto reach = static_cast<long long>(9 * placed.size() + 1);
  for (long long d = 0; d <= reach; ++d)
    for (long long c : {m - d, m + d})
      if (c >= 1 && !collides(c, placed)) return c;
  throw Error("linearityMultisineTones(): no free grid frequency near the tone");
}

}  // namespace

double commonPeriod(const std::vector<double>& periods) {
  if (periods.empty()) throw Error("commonPeriod(): no periods");
  long long lcm = 1;
  for (double t : periods) {
    if (!(t > 0.0) || !(t < 3600.0))
      throw Error("commonPeriod(): periods must be within (0, 3600) s");
    const long long ms = std::llround(t * 1000.0);
    lcm = std::lcm(lcm, ms);
    if (lcm > 3'600'000)
      throw Error("commonPeriod(): the periods have no common period within 3600 s");
  }
  return static_cast<double>(lcm) / 1000.0;
}

MultisineTones linearityMultisineTones(const std::vector<double>& periods, double common) {
  MultisineTones tones;
  tones.commonPeriod_s = common > 0.0 ? common : commonPeriod(periods);
  for (double t : periods)
    if (!(t > 0.0) || t > tones.commonPeriod_s * (1.0 + 1e-9))
      throw Error("linearityMultisineTones(): every period must be within (0, common period]");
  std::vector<std::size_t> order(periods.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return periods[a] > periods[b]; });
  std::vector<long long> placed;
  tones.frequencies_hz.assign(periods.size(), 0.0);
  for (std::size_t k : order) {
    const long long m = freeIndex(std::llround(tones.commonPeriod_s / periods[k]), placed);
    placed.push_back(m);
    tones.frequencies_hz[k] = static_cast<double>(m) / tones.commonPeriod_s;
  }
  return tones;
}

StandProgram makeRestProgram(double duration_s, const StandLimits& limits) {
  validateLimits(limits);
  if (!(duration_s > 0.0) || !std::isfinite(duration_s))
    throw Error("makeRestProgram(): need a positive duration");
  StandProgram p;
  const auto samples = static_cast<std::size_t>(std::ceil(duration_s)) + 1;
  p.waveform = Waveform{1.0, std::vector<double>(samples, 0.0)};
  p.duration_s = static_cast<double>(samples - 1);
  p.limits = limits;
  p.description = detail::formatText("rest: the stand held at 0 deg for %.4g s", p.duration_s);
  return p;
}

StandProgram makeHarmonicProgram(double period, double amplitude, std::size_t cycles, double ramp,
                                 const StandLimits& limits) {
  validateLimits(limits);
  if (!(period > 0.0) || !(amplitude > 0.0) || cycles < 1 || !(ramp >= 0.0))
    throw Error("makeHarmonicProgram(): need period > 0, amplitude > 0, cycles >= 1, ramp >= 0");
  StandProgram p;
  p.harmonics = {{1.0 / period, amplitude, 0.0}};
  p.duration_s = runDuration(period, static_cast<double>(cycles), ramp);
  p.ramp_s = ramp;
  p.limits = limits;
  p.description = detail::formatText("linearity: %.4g deg at T = %.4g s, %zu cycles", amplitude,
                                     period, cycles);
  refuseOutsideLimits(p, limits);
  const MotionPeaks peaks = programPeaks(p);
  p.fidelity.peakAngle_deg = peaks.angle_deg;
  p.fidelity.peakRate_dps = peaks.rate_dps;
  p.fidelity.peakAcc_dps2 = peaks.acc_dps2;
  p.fidelity.crestFactor = std::sqrt(2.0);
  return p;
}

StandProgram makeLinearityMultisine(const std::vector<double>& periods, double peak,
                                    std::size_t repeats, double ramp, const StandLimits& limits,
                                    double commonPeriod_s) {
  validateLimits(limits);
  if (!(peak > 0.0) || repeats < 1 || !(ramp >= 0.0))
    throw Error("makeLinearityMultisine(): need peak > 0, repeats >= 1, ramp >= 0");
  const MultisineTones tones = linearityMultisineTones(periods, commonPeriod_s);
  const double common = tones.commonPeriod_s;
  StandProgram p;
  for (double f : tones.frequencies_hz) p.harmonics.push_back({f, 1.0, 0.0});
  p.duration_s = runDuration(common, static_cast<double>(repeats), ramp);
  p.ramp_s = ramp;
  p.limits = limits;
  detail::schroederPhases(p.harmonics);
  detail::clipPhases(p.harmonics, common, 0, 100);
  const double scale = peak / detail::steadyPeak(p.harmonics, common, 0);
  for (auto& h : p.harmonics) h.amplitude_deg *= scale;
  // steadyPeak samples 16 points per cycle of the highest tone and can miss the peak by up to
  // 2 %: trued up on the program's finely sampled peak (0.5 % for the paper's periods).
  const double trim = peak / programPeaks(p).angle_deg;
  for (auto& h : p.harmonics) h.amplitude_deg *= trim;
  p.description =
      detail::formatText("linearity multisine: %zu periods, peak %.4g deg", periods.size(), peak);
  refuseOutsideLimits(p, limits);
  const MotionPeaks peaks = programPeaks(p);
  p.fidelity.peakAngle_deg = peaks.angle_deg;
  p.fidelity.peakRate_dps = peaks.rate_dps;
  p.fidelity.peakAcc_dps2 = peaks.acc_dps2;
  p.fidelity.crestFactor = crestFactor(p.harmonics, common);
  return p;
}

}  // namespace rb::program
