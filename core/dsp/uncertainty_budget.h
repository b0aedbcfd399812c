#pragma once
// The GUM budget's plain types (uncertainty.h computes them): part of every analysis result.
#include <string>
#include <vector>

namespace rb::dsp {

inline constexpr double kTypeBDof = 50.0;

struct UncertaintyComponent {
  std::string source;  // "statistical", "reference standard", "timing", "interpolation",
                       // "quantisation (reference)", "quantisation (device)", "target reproduction"
  char type = 'B';     // 'A' or 'B'
  double u_deg = 0.0;
  double dof = kTypeBDof;
};

// The sensor's noise at rest, from a rest run (the stand held still): its overlapping Allan
// deviation of the angle over octave taus and the IEEE Std 952 model fitted to it
// (noise/stability.h), sigma^2(tau) = N^2/tau + (2 ln 2/pi) B^2 + K^2 tau/3. The budget's
// "sensor drift (at rest)" component is read from it (uncertainty.h, restDrift).
struct RestNoise {
  std::vector<double> tau_s, sigma_deg;  // increasing taus
  double white = 0.0;                    // N, deg s^0.5 (0: not in the fit)
  double biasInstability = 0.0;          // B, deg
  double randomWalk = 0.0;               // K, deg / s^0.5
  double record_s = 0.0;                 // the rest record's length
};

struct UncertaintyBudget {
  std::vector<UncertaintyComponent> budget;
  double combined_deg = 0.0;
  double effectiveDof = 0.0;
  double coverageFactor = 0.0;  // for 95 %
  double expanded_deg = 0.0;    // U = k u_c
  // How a component was obtained when that needs saying (the sensor drift at rest read from
  // its noise model beyond the rest record), one sentence each.
  std::vector<std::string> notes;
};

}  // namespace rb::dsp
