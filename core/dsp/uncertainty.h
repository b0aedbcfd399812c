#pragma once
// The GUM uncertainty budget of the RMS dynamic error sigma (JCGM 100:2008) and the decision
// rule built on it (ILAC-G8:09/2019; ISO/IEC 17025:2017 7.8.6). docs/method.md, "Budget".
//
// Type A: the sampling variability of sigma^ (error_split.h), u = sqrt(var D^) / (2 sigma), with
// nu = 2 D^2 / var D^. Type B, each a standard uncertainty of sigma with sensitivity 1:
//   the reference angle standard     u_ref (given; the stand's calibration certificate)
//   timing between the streams       u_t * RMS of the reference's rate, from its spectrum
//   the interpolation residual       the interpolator's ripple on the motion, and the motion
//                                    above its passband that the faster record loses
//   quantisation of each record      q / sqrt(12), q its resolution (estimated from the data)
//   reproduction of the target       0.5 * (relative RMS error of the reproduced spectrum)
//                                    * the motion-coherent sigma, when a target exists
//   sensor drift (at rest)           the overlapping Allan deviation of the sensor at rest at
//                                    tau = T/2, T the analysed record's duration, when a rest
//                                    run was recorded (restDrift; docs/method.md, "Budget")
// The inputs are independent, so u_c is their root sum of squares; nu_eff by
// Welch-Satterthwaite (GUM G.4.1); k the Student t quantile for 95 % at nu_eff; U = k u_c.
// Type B components carry nu = 50 (GUM G.4.2: their u is reliable to about 10 %).
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dsp/dynamic_error.h"
#include "dsp/uncertainty_budget.h"

namespace rb::dsp {

struct UncertaintyInputs {
  double referenceUncertainty_deg = 0.0;  // standard uncertainty of the reference angle
  double timeUncertainty_s = 0.0;         // standard uncertainty of the timing between streams
  double interpolationPassband_hz = 0.0;  // AlignedPair::interpolationPassbandHz; 0: none
  double referenceResolution_deg = 0.0;   // quantisation steps (quantisationStep())
  double deviceResolution_deg = 0.0;
  std::optional<double> targetReproduction;  // relative RMS error of the reproduced spectrum
  std::optional<RestNoise> restNoise;        // the sensor at rest, when a rest run exists
};

// The sensor's slow wander within a record of duration_s that the analysis, removing the mean
// error and treating the rest as stationary, counts as dynamic error: the rest record's
// overlapping Allan deviation at tau = duration_s / 2, interpolated log-log between its taus;
// outside them (tau beyond the rest record's largest, or below its smallest), the fitted model.
struct RestDrift {
  double u_deg = 0.0;
  double tau_s = 0.0;
  bool extrapolated = false;  // from the model, outside the measured taus
};
// Throws rb::Error when the noise holds no points or the duration is not positive.
RestDrift restDrift(const RestNoise& noise, double duration_s);
// The fitted model's deviation at tau: sqrt(N^2/tau + (2 ln 2/pi) B^2 + K^2 tau/3).
double restNoiseModelSigma(const RestNoise& noise, double tau_s);

UncertaintyBudget makeBudget(const AnalysisResult& result, const UncertaintyInputs& inputs,
                             double confidence = 0.95);

// The resolution of quantised values (the smallest step between neighbours of which nearly all
// steps are whole multiples), 0 when the values are not visibly quantised.
double quantisationStep(std::span<const double> values);

// Two-sided Student t quantile: P(|t| <= k) = confidence at nu degrees of freedom (nu >= 1).
double studentCoverageFactor(double nu, double confidence = 0.95);

// The decision rule on sigma against the tolerance T (ILAC-G8:09/2019, sec. 4):
//   guarded acceptance (w = U): pass when sigma + U <= T, fail when sigma - U > T, otherwise
//   "no statement"; simple acceptance (w = 0): pass when sigma <= T, else fail.
enum class DecisionRule { Guarded, Simple };
enum class Decision { Pass, Fail, NoStatement };

Decision decide(double sigma_deg, double expanded_deg, double tolerance_deg, DecisionRule rule);
std::string decisionName(Decision d);          // "pass", "fail", "no statement"
std::string decisionRuleName(DecisionRule r);  // "guarded", "simple"
std::optional<DecisionRule> parseDecisionRule(const std::string& name);

}  // namespace rb::dsp
