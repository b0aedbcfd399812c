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

struct UncertaintyBudget {
  std::vector<UncertaintyComponent> budget;
  double combined_deg = 0.0;
  double effectiveDof = 0.0;
  double coverageFactor = 0.0;  // for 95 %
  double expanded_deg = 0.0;    // U = k u_c
};

}  // namespace rb::dsp
