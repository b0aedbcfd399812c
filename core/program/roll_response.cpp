#include "program/roll_response.h"

#include <cmath>
#include <numbers>

#include "dsp/error.h"

namespace rb::program {
namespace {

void validate(const RollModel& m) {
  if (!(m.naturalPeriod_s > 0.0) || !std::isfinite(m.naturalPeriod_s))
    throw Error("rollSpectrum(): natural roll period must be positive");
  if (!(m.dampingRatio > 0.0 && m.dampingRatio < 1.0))
    throw Error("rollSpectrum(): roll damping ratio must be within (0, 1)");
  if (!(m.slopeCoefficient > 0.0) || !std::isfinite(m.slopeCoefficient))
    throw Error("rollSpectrum(): effective wave slope coefficient must be positive");
}

}  // namespace

double rollRao(const RollModel& m, double f_hz) {
  const double r = f_hz * m.naturalPeriod_s;
  const double a = 1.0 - r * r, b = 2.0 * m.dampingRatio * r;
  return 1.0 / std::sqrt(a * a + b * b);
}

double rollPerWaveAmplitude(const RollModel& m, double f_hz) {
  const double w = 2.0 * std::numbers::pi * f_hz;
  return rollRao(m, f_hz) * m.slopeCoefficient * w * w / kGravity * 180.0 / std::numbers::pi;
}

dsp::Spectrum rollSpectrum(const SeaSpectrum& sea, const RollModel& model, double maxFrequency_hz,
                           double step_hz) {
  validate(model);
  if (!(step_hz > 0.0) || !(maxFrequency_hz > step_hz))
    throw Error("rollSpectrum(): need 0 < step < maximum frequency");
  const auto bins = static_cast<std::size_t>(std::floor(maxFrequency_hz / step_hz + 1e-9)) + 1;
  dsp::Spectrum s;
  s.frequency_hz.resize(bins);
  s.density.resize(bins);
  for (std::size_t j = 0; j < bins; ++j) {
    const double f = static_cast<double>(j) * step_hz;
    const double g = rollPerWaveAmplitude(model, f);
    s.frequency_hz[j] = f;
    s.density[j] = g * g * sea.density(f);
  }
  return s;
}

}  // namespace rb::program
