#pragma once
// A ship's roll in beam seas as a 1-DOF linear oscillator driven by the wave slope.
// References: Lloyd, "Seakeeping: Ship Behaviour in Rough Weather" (1989), ch. 6 and 10;
// Lewis (ed.), "Principles of Naval Architecture" vol. III (SNAME 1989), ch. 8.
//
//   phi'' + 2 zeta omega_n phi' + omega_n^2 phi = omega_n^2 mu alpha(t),
//   alpha = k zeta_a with k = omega^2 / g (deep water): the wave slope, rad per metre of elevation,
//   RAO |H(omega)| = 1 / sqrt((1 - r^2)^2 + (2 zeta r)^2), r = omega / omega_n,
//   S_phi(f) = |H|^2 mu^2 (omega^2 / g)^2 S_zeta(f) * (180/pi)^2   [deg^2/Hz].
// mu is the effective wave slope coefficient (1 for a small ship; < 1 for a large beam/draught).
#include "dsp/spectrum.h"
#include "program/sea_spectrum.h"

namespace rb::program {

struct RollModel {
  double naturalPeriod_s = 10.0;  // T_phi > 0
  double dampingRatio = 0.1;      // zeta, 0 < zeta < 1
  double slopeCoefficient = 1.0;  // mu > 0
};

constexpr double kGravity = 9.80665;  // m/s^2

// |phi| per |alpha| at f_hz (dimensionless, the roll RAO on wave slope).
double rollRao(const RollModel& model, double f_hz);
// Roll amplitude (deg) per metre of wave amplitude at f_hz.
double rollPerWaveAmplitude(const RollModel& model, double f_hz);

// The roll spectrum, deg^2/Hz, on f_j = j step_hz, 0 <= f <= maxFrequency_hz.
// step_hz > 0, maxFrequency_hz > step_hz. Throws rb::Error for bad arguments.
dsp::Spectrum rollSpectrum(const SeaSpectrum& sea, const RollModel& model,
                           double maxFrequency_hz = 0.5, double step_hz = 0.0005);

}  // namespace rb::program
