#include "program/servo_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dsp/error.h"

namespace rb::program {

ServoModel::ServoModel(const ServoParameters& p) : p_(p) {
  if (!(p.naturalFrequency_hz > 0.0) || !std::isfinite(p.naturalFrequency_hz))
    throw Error("ServoModel(): natural frequency must be positive");
  if (!(p.dampingRatio > 0.0) || !std::isfinite(p.dampingRatio))
    throw Error("ServoModel(): damping ratio must be positive");
  if (!(p.delay_s >= 0.0) || !std::isfinite(p.delay_s))
    throw Error("ServoModel(): delay must not be negative");
  if (!std::isfinite(p.gain)) throw Error("ServoModel(): gain must be finite");
}

std::complex<double> ServoModel::response(double f) const {
  const double w = 2.0 * std::numbers::pi * f, wn = 2.0 * std::numbers::pi * p_.naturalFrequency_hz;
  const std::complex<double> den(wn * wn - w * w, 2.0 * p_.dampingRatio * wn * w);
  return p_.gain * wn * wn * std::polar(1.0, -w * p_.delay_s) / den;
}

std::vector<double> ServoModel::simulate(std::span<const double> command, double rate) const {
  if (!(rate > 0.0)) throw Error("ServoModel::simulate(): rate must be positive");
  std::vector<double> out(command.size());
  if (command.empty()) return out;
  const double wn = 2.0 * std::numbers::pi * p_.naturalFrequency_hz, z = p_.dampingRatio;
  const double last = static_cast<double>(command.size() - 1);
  // The delayed command, linearly interpolated; held at the ends.
  const auto input = [&](double t) {
    const double u = std::clamp((t - p_.delay_s) * rate, 0.0, last);
    const auto i = std::min(static_cast<std::size_t>(u), command.size() - 1);
    const std::size_t j = std::min(i + 1, command.size() - 1);
    return p_.gain * (command[i] + (u - static_cast<double>(i)) * (command[j] - command[i]));
  };
  const auto accel = [&](double t, double x, double v) {
    return wn * wn * (input(t) - x) - 2.0 * z * wn * v;
  };
  const int sub = std::max(1, static_cast<int>(std::ceil(wn / (0.1 * rate))));
  const double h = 1.0 / (rate * sub);
  double x = input(0.0), v = 0.0;  // at rest at the first command
  out[0] = x;
  for (std::size_t i = 1; i < command.size(); ++i) {
    for (int s = 0; s < sub; ++s) {
      const double t = (static_cast<double>(i - 1) + static_cast<double>(s) / sub) / rate;
      const double k1x = v, k1v = accel(t, x, v);
      const double k2x = v + 0.5 * h * k1v,
                   k2v = accel(t + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v,
                   k3v = accel(t + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = accel(t + h, x + h * k3x, v + h * k3v);
      x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    out[i] = x;
  }
  return out;
}

}  // namespace rb::program
