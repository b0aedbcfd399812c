// The stand programs of the linearity stage: one harmonic, or all periods in one multisine.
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
                                    std::size_t repeats, double ramp, const StandLimits& limits) {
  validateLimits(limits);
  if (!(peak > 0.0) || repeats < 1 || !(ramp >= 0.0))
    throw Error("makeLinearityMultisine(): need peak > 0, repeats >= 1, ramp >= 0");
  const double common = commonPeriod(periods);
  StandProgram p;
  for (double t : periods) p.harmonics.push_back({1.0 / t, 1.0, 0.0});
  p.duration_s = runDuration(common, static_cast<double>(repeats), ramp);
  p.ramp_s = ramp;
  p.limits = limits;
  detail::schroederPhases(p.harmonics);
  detail::clipPhases(p.harmonics, common, 0, 100);
  const double scale = peak / detail::steadyPeak(p.harmonics, common, 0);
  for (auto& h : p.harmonics) h.amplitude_deg *= scale;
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
