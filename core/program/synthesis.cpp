#include "program/synthesis.h"

#include <cmath>
#include <string>

#include "program/synthesis_internal.h"

namespace rb::program {
namespace {

const char* const kQuantity[] = {"angle", "rate", "acceleration"};

void validate(const dsp::Spectrum& target, const SynthesisOptions& o) {
  if (o.harmonics < 1 || o.harmonics > 2000)
    throw Error("synthesizeProgram(): the number of harmonics must be within 1..2000");
  if (!(o.duration_s > 0.0) || !std::isfinite(o.duration_s))
    throw Error("synthesizeProgram(): duration must be positive");
  if (!(o.ramp_s >= 0.0) || !(2.0 * o.ramp_s < o.duration_s))
    throw Error("synthesizeProgram(): the ramps must satisfy 0 <= 2 ramp < duration");
  if (!(o.bandShare > 0.0 && o.bandShare < 1.0))
    throw Error("synthesizeProgram(): band share must be within (0, 1)");
  if (!(o.limitMargin >= 0.0 && o.limitMargin < 0.5))
    throw Error("synthesizeProgram(): limit margin must be within [0, 0.5)");
  if (target.frequency_hz.size() < 2 || target.frequency_hz.size() != target.density.size())
    throw Error("synthesizeProgram(): the target spectrum has fewer than 2 points");
  for (std::size_t j = 0; j < target.density.size(); ++j) {
    if (!std::isfinite(target.density[j]) || target.density[j] < 0.0)
      throw Error("synthesizeProgram(): target density at point " + std::to_string(j) +
                  " is negative or not finite");
    if (j > 0 && !(target.frequency_hz[j] > target.frequency_hz[j - 1]))
      throw Error("synthesizeProgram(): target frequencies are not increasing at point " +
                  std::to_string(j));
  }
}

// Index of the quantity (angle, rate, acceleration) whose limit is used most.
int bindingQuantity(const LimitUse& u) {
  if (u.angle >= u.rate && u.angle >= u.acc) return 0;
  return u.rate >= u.acc ? 1 : 2;
}

double quantityUse(const LimitUse& u, int q) {
  return q == 0 ? u.angle : q == 1 ? u.rate : u.acc;
}

LimitUse measureUse(const StandProgram& p, const StandLimits& limits, double margin) {
  const LimitUse u = limitUse(programPeaks(p), limits);
  const double k = 1.0 / (1.0 - margin);
  return {u.angle * k, u.rate * k, u.acc * k};
}

void scaleAmplitudes(StandProgram& p, double factor) {
  for (auto& h : p.harmonics) h.amplitude_deg *= factor;
  if (p.waveform)
    for (auto& v : p.waveform->angle_deg) v *= factor;
}

}  // namespace

void fitWithinLimits(StandProgram& p, const StandLimits& limits, const FitOptions& o) {
  const LimitUse use = measureUse(p, limits, o.limitMargin);
  if (use.worst() <= 1.0) return;
  const int q = bindingQuantity(use);
  const double loss_db = 20.0 * std::log10(use.worst());
  const double peak = quantityUse(use, q) * (1.0 - o.limitMargin);
  const std::string what =
      std::string("the peak ") + kQuantity[q] + " is " +
      detail::formatText("%.3g x the stand's limit (%.2f dB over)", peak, loss_db);
  const auto quantity = static_cast<SynthesisRefused::Quantity>(q);
  if (!o.allowScaling)
    throw SynthesisRefused(what + "; scaling is not allowed", quantity, peak, loss_db,
                           std::nullopt);
  if (loss_db > o.maxScaleLoss_db)
    throw SynthesisRefused(what + ", more than the " +
                               detail::formatText("%.1f dB", o.maxScaleLoss_db) +
                               " that scaling may take off; the target is beyond this stand",
                           quantity, peak, loss_db, o.maxScaleLoss_db);
  scaleAmplitudes(p, 1.0 / use.worst());
  p.fidelity.scaled = true;
  p.fidelity.warnings.push_back(what + detail::formatText("; amplitudes scaled by %.4f (%.2f dB)",
                                                          1.0 / use.worst(), -loss_db));
}

SynthesisResult synthesizeProgram(const dsp::Spectrum& target, const StandLimits& limits,
                                  const SynthesisOptions& o) {
  validate(target, o);
  validateLimits(limits);
  const double period = o.duration_s - 2.0 * o.ramp_s;
  auto layout = detail::layoutBands(target, limits, period, o.harmonics, o.bandShare);
  SynthesisResult out;
  StandProgram& p = out.program;
  p.harmonics = std::move(layout.harmonics);
  p.duration_s = o.duration_s;
  p.ramp_s = o.ramp_s;
  p.limits = limits;
  p.fidelity.warnings = std::move(layout.warnings);
  if (o.phases == PhaseMethod::Random) {
    detail::randomPhases(p.harmonics, o.seed);
    p.phases = {"random", o.seed};
  } else {
    detail::schroederPhases(p.harmonics);
    p.phases = {"minimum crest", std::nullopt};
  }
  const LimitUse use = measureUse(p, limits, o.limitMargin);
  if (o.phases == PhaseMethod::MinimumCrest || use.worst() > 1.0) {
    const int q = bindingQuantity(use);
    detail::clipPhases(p.harmonics, period, q, o.clippingIterations);
    if (o.phases == PhaseMethod::Random) {
      p.phases.method = "random, clipped";
      p.fidelity.warnings.push_back(
          std::string("the ") + kQuantity[q] +
          " limit bound with random phases: phases optimised for crest factor");
    }
  }
  fitWithinLimits(p, limits, {o.allowScaling, o.maxScaleLoss_db, o.limitMargin});
  out.bandEdges_hz = std::move(layout.edges_hz);
  out.prediction = predictProgram(p, target, out.bandEdges_hz);
  p.fidelity.bandErrorDbMax = out.prediction.bandErrorDbMax;
  p.fidelity.crestFactor = out.prediction.crestFactor;
  p.fidelity.peakAngle_deg = out.prediction.peaks.angle_deg;
  p.fidelity.peakRate_dps = out.prediction.peaks.rate_dps;
  p.fidelity.peakAcc_dps2 = out.prediction.peaks.acc_dps2;
  p.description = "multisine: " + std::to_string(p.harmonics.size()) + " harmonics over " +
                  detail::formatText("%.0f s, ramps %.0f s", p.duration_s, p.ramp_s);
  return out;
}

}  // namespace rb::program
