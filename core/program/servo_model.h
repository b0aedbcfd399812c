#pragma once
// A stand's servo as a second-order system with a pure delay:
//   theta'' + 2 zeta omega_n theta' + omega_n^2 theta = gain omega_n^2 u(t - delay),
//   H(f) = gain omega_n^2 exp(-j omega delay) / (omega_n^2 - omega^2 + 2 j zeta omega_n omega).
// The time response integrates the command linearly interpolated between samples (RK4, fixed
// sub-steps, omega_n h <= 0.1), starting at rest at the first command (theta = gain u_0);
// before t = delay the delayed command is its first sample.
#include <complex>
#include <span>
#include <vector>

namespace rb::program {

struct ServoParameters {
  double naturalFrequency_hz = 2.0;  // f_n > 0
  double dampingRatio = 0.7;         // zeta > 0
  double delay_s = 0.0;              // >= 0
  double gain = 1.0;                 // static gain
};

class ServoModel {
 public:
  explicit ServoModel(const ServoParameters& parameters);  // throws rb::Error when out of range
  const ServoParameters& parameters() const { return p_; }

  std::complex<double> response(double f_hz) const;
  // The stand's angle for a command sampled at rate_hz > 0; same length as the command.
  std::vector<double> simulate(std::span<const double> command, double rate_hz) const;

 private:
  ServoParameters p_;
};

}  // namespace rb::program
