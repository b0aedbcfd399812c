#pragma once
// A stand program: what the motion stand is asked to do. Either a multisine (a sum of
// harmonics on whole cycles of the duration) or a sampled waveform, always with cosine ramps in
// and out, and always made for a stand's limits. The contract between program synthesis
// (core/program), the stand drivers (hardware/) and the program file (docs/program-format.md).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rb::program {

// frequency_hz > 0, amplitude_deg >= 0, phase_rad: angle(t) += A sin(2 pi f t + phi).
struct Harmonic {
  double frequency_hz = 0.0;
  double amplitude_deg = 0.0;
  double phase_rad = 0.0;
};

// What the stand can do; a program must stay inside every limit.
struct StandLimits {
  double maxAngle_deg = 30.0;
  double maxRate_dps = 30.0;     // deg/s
  double maxAcc_dps2 = 60.0;     // deg/s^2
  double minFrequency_hz = 0.0;  // the stand's frequency band
  double maxFrequency_hz = 2.0;
};

// A waveform program: samples at rate_hz, replayed with linear interpolation.
struct Waveform {
  double rate_hz = 0.0;
  std::vector<double> angle_deg;
};

// Predicted fidelity against the target spectrum, filled by synthesis.
struct Fidelity {
  double bandErrorDbMax = 0.0;  // largest |dB| error of a band's variance
  double crestFactor = 0.0;     // peak / RMS of the angle
  double peakAngle_deg = 0.0, peakRate_dps = 0.0, peakAcc_dps2 = 0.0;
  bool scaled = false;  // amplitudes were scaled down to fit the limits
  std::vector<std::string> warnings;
};

// How a multisine's phases were chosen, so that the program can be made again: "random" (seeded:
// the crest factor of a Gaussian sea, ~3-4), "minimum crest" (Schroeder's phases, then iterative
// clipping) or "random, clipped" (random phases that bound a limit, then clipped). Empty: not
// recorded (a program read from a file that did not say).
struct PhaseChoice {
  std::string method;
  std::optional<std::uint64_t> seed;  // of the random phases
};

struct StandProgram {
  std::vector<Harmonic> harmonics;  // empty for a waveform program
  PhaseChoice phases;
  std::optional<Waveform> waveform;
  double duration_s = 0.0;  // including the ramps
  double ramp_s = 0.0;      // cosine ramp in and out
  StandLimits limits;
  Fidelity fidelity;
  std::string description;
};

}  // namespace rb::program
