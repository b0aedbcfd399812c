#include "program/equalisation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dsp/error.h"
#include "program/sine_fit.h"
#include "program/synthesis.h"

namespace rb::program {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void validate(const StandProgram& target, const EqualisationOptions& o) {
  if (target.waveform || target.harmonics.empty())
    throw Error("Equaliser(): the target must be a multisine program");
  if (!(o.tolerance_db > 0.0)) throw Error("Equaliser(): tolerance must be positive");
  if (o.maxIterations < 1) throw Error("Equaliser(): need at least one iteration");
  if (!(o.maxStep_db > 0.0))
    throw Error("Equaliser(): the largest correction step must be positive");
  if (!(o.settling_s >= 0.0)) throw Error("Equaliser(): settling time must not be negative");
}

// The steady part of a run: after the ramp in and the settling time, before the ramp out.
dsp::UniformSeries steadyPart(const dsp::UniformSeries& run, const StandProgram& p,
                              double settling) {
  const double from = p.ramp_s + settling, to = p.duration_s - p.ramp_s;
  const auto first =
      static_cast<std::ptrdiff_t>(std::max(0.0, std::ceil((from - run.start_s) * run.rate_hz)));
  const auto last =
      std::min(static_cast<std::ptrdiff_t>(run.size()),
               static_cast<std::ptrdiff_t>(std::floor((to - run.start_s) * run.rate_hz)));
  if (last - first < 16)
    throw Error("Equaliser::update(): the run holds too little of the program's steady part");
  dsp::UniformSeries out{run.start_s + static_cast<double>(first) / run.rate_hz, run.rate_hz, {}};
  out.value.assign(run.value.begin() + first, run.value.begin() + last);
  return out;
}

}  // namespace

Equaliser::Equaliser(StandProgram target, const EqualisationOptions& options)
    : target_(std::move(target)), command_(target_), options_(options) {
  validate(target_, options_);
}

const EqualisationStep& Equaliser::update(const dsp::UniformSeries& measured) {
  if (exhausted()) throw Error("Equaliser::update(): the iterations are used up");
  const dsp::UniformSeries steady = steadyPart(measured, command_, options_.settling_s);
  std::vector<double> f;
  for (const auto& h : command_.harmonics) f.push_back(h.frequency_hz);
  const SineFit fit = fitSines(steady, f);
  EqualisationStep step;
  step.iteration = history_.size() + 1;
  std::vector<double> amplitude, phase;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const auto& c = fit.components[k];
    const double phi = wrapPhase(c.phase_rad - kTwoPi * f[k] * steady.start_s);  // program clock
    amplitude.push_back(c.amplitude);
    phase.push_back(phi);
    const Harmonic& t = target_.harmonics[k];
    if (!(t.amplitude_deg > 0.0)) continue;
    const double level = 20.0 * std::log10(std::max(c.amplitude, 1e-12) / t.amplitude_deg);
    const double lag = wrapPhase(phi - t.phase_rad) * kDegPerRad;
    step.levelError_db.push_back(level);
    step.phaseError_deg.push_back(lag);
    step.maxLevelError_db = std::max(step.maxLevelError_db, std::abs(level));
    step.maxPhaseError_deg = std::max(step.maxPhaseError_deg, std::abs(lag));
  }
  step.withinTolerance = step.maxLevelError_db <= options_.tolerance_db;
  if (!step.withinTolerance) correct(amplitude, phase, step);
  history_.push_back(std::move(step));
  return history_.back();
}

void Equaliser::correct(const std::vector<double>& amplitude, const std::vector<double>& phase,
                        EqualisationStep& step) {
  const double maxFactor = std::pow(10.0, options_.maxStep_db / 20.0);
  for (std::size_t k = 0; k < amplitude.size(); ++k) {
    Harmonic& c = command_.harmonics[k];
    const Harmonic& t = target_.harmonics[k];
    if (!(t.amplitude_deg > 0.0) || !(c.amplitude_deg > 0.0)) continue;
    const double wanted = amplitude[k] > 0.0 ? t.amplitude_deg / amplitude[k] : maxFactor;
    c.amplitude_deg *= std::clamp(wanted, 1.0 / maxFactor, maxFactor);
    if (options_.correctPhase) c.phase_rad = wrapPhase(c.phase_rad + t.phase_rad - phase[k]);
  }
  command_.fidelity.warnings.clear();
  command_.fidelity.scaled = false;
  fitWithinLimits(command_, command_.limits, {true, 1e9, options_.limitMargin});
  step.warnings = command_.fidelity.warnings;
}

}  // namespace rb::program
