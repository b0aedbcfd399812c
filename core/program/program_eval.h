#pragma once
// Evaluating a stand program: the commanded angle, rate and acceleration at a time, and the
// program sampled at a rate. Used by the limit checks, the stand drivers and the simulators.
//
// angle(t) = w(t) s(t), 0 <= t <= duration_s, where
//   s(t) = sum_k A_k sin(2 pi f_k t + phi_k)           (multisine), or the waveform's samples
//          interpolated linearly at t (waveform program, sample i at t = i / rate_hz);
//   w(t) = (1 - cos(pi t / ramp_s)) / 2 for t < ramp_s, 1 in the middle, and the mirror image
//          over the last ramp_s (w = 1 everywhere when ramp_s == 0).
// Outside [0, duration_s] the angle is 0. Rate and acceleration are the exact derivatives of
// w s for a multisine (product rule with the analytic ramp derivatives); for a waveform, s' and
// s'' are the central differences of the samples, interpolated linearly.
#include <cstddef>
#include <vector>

#include "program/stand_program.h"

namespace rb::program {

struct MotionState {
  double angle_deg = 0.0;
  double rate_dps = 0.0;  // deg/s
  double acc_dps2 = 0.0;  // deg/s^2
};

// The motion sampled at t_i = i / rate_hz, i = 0 .. floor(duration_s * rate_hz).
struct SampledMotion {
  double rate_hz = 0.0;
  std::vector<double> angle_deg, rate_dps, acc_dps2;
  std::size_t size() const { return angle_deg.size(); }
};

// Largest magnitudes of the motion.
struct MotionPeaks {
  double angle_deg = 0.0, rate_dps = 0.0, acc_dps2 = 0.0;
};

// The ramp weight w(t) and its first two derivatives (1/s, 1/s^2).
struct RampWeight {
  double value = 1.0, first = 0.0, second = 0.0;
};
RampWeight rampWeight(double t_s, double duration_s, double ramp_s);

// The commanded motion at time t_s (seconds from the program's start).
MotionState evaluate(const StandProgram& program, double t_s);

// The whole program sampled at rate_hz > 0 (multisines by rotating phasors, re-anchored every
// 1024 samples, so the cost is a few complex products per harmonic and sample).
SampledMotion sampleMotion(const StandProgram& program, double rate_hz);
// Only the angle, at rate_hz > 0: what a stand replays.
std::vector<double> sampleAngle(const StandProgram& program, double rate_hz);

MotionPeaks peaksOf(const SampledMotion& motion);

// A rate at which sampled peaks are within 0.5 % of the continuous ones: 32 samples per period
// of the highest frequency in the motion — the program's plus the ramp's 1 / (2 ramp_s) —
// at least 4 Hz. A waveform program: its own rate.
double checkRate(const StandProgram& program);

// The peaks of the program: sampled at checkRate(), and evaluated at the ends of the ramps
// (where the acceleration jumps) and at the program's end.
MotionPeaks programPeaks(const StandProgram& program);

// The highest frequency present, Hz (a waveform: its Nyquist frequency).
double highestFrequency(const StandProgram& program);

}  // namespace rb::program
