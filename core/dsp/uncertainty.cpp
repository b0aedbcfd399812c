#include "dsp/uncertainty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "dsp/error.h"
#include "dsp/interpolation.h"

namespace rb::dsp {
namespace {

// Continued fraction of the regularised incomplete beta I_x(a, b) (modified Lentz).
double betaContinuedFraction(double a, double b, double x) {
  const double tiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m < 10000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + aa * d;
    c = 1.0 + aa / c;
    d = 1.0 / (std::fabs(d) < tiny ? tiny : d);
    c = std::fabs(c) < tiny ? tiny : c;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + aa * d;
    c = 1.0 + aa / c;
    d = 1.0 / (std::fabs(d) < tiny ? tiny : d);
    c = std::fabs(c) < tiny ? tiny : c;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < 1e-15) break;
  }
  return h;
}

double regularizedBeta(double a, double b, double x) {
  if (x <= 0) return 0.0;
  if (x >= 1) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * betaContinuedFraction(a, b, x) / a;
  return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;
}

// P(|t| <= k) for Student's t with nu degrees of freedom.
double twoSidedProbability(double k, double nu) {
  return 1.0 - regularizedBeta(0.5 * nu, 0.5, nu / (nu + k * k));
}

double rootSumOfSquares(const std::vector<UncertaintyComponent>& b) {
  double s = 0.0;
  for (const auto& c : b) s += c.u_deg * c.u_deg;
  return std::sqrt(s);
}

// Welch-Satterthwaite, GUM eq. (G.2b).
double effectiveDof(const std::vector<UncertaintyComponent>& b, double combined) {
  double s = 0.0;
  for (const auto& c : b)
    if (c.u_deg > 0) s += std::pow(c.u_deg, 4) / c.dof;
  return s > 0 ? std::pow(combined, 4) / s : 1e9;
}

// RMS of the reference and of its rate, and the RMS above f, from its Welch PSD.
struct MotionMoments {
  double rms = 0.0, rateRms = 0.0, rmsAbove = 0.0;
};

MotionMoments motionMoments(const Spectrum& s, double above_hz) {
  MotionMoments m;
  if (s.frequency_hz.size() < 2) return m;
  const double df = s.step_hz();
  double var = 0.0, rate = 0.0, high = 0.0;
  for (std::size_t j = 0; j < s.density.size(); ++j) {
    const double w = 2.0 * std::numbers::pi * s.frequency_hz[j];
    var += s.density[j] * df;
    rate += w * w * s.density[j] * df;
    if (above_hz > 0 && s.frequency_hz[j] > above_hz) high += s.density[j] * df;
  }
  m.rms = std::sqrt(var);
  m.rateRms = std::sqrt(rate);
  m.rmsAbove = std::sqrt(high);
  return m;
}

// The sensor's bias wander within the record, read from its noise at rest: the analysis removes
// the record's mean error, so a wander slower than the record is left out and one within it is
// counted; sigma_A(T/2) is the RMS difference of means over halves of the record.
void addRestDrift(UncertaintyBudget& b, const RestNoise& noise, double duration_s) {
  const RestDrift d = restDrift(noise, duration_s);
  b.budget.push_back({"sensor drift (at rest)", 'B', d.u_deg, kTypeBDof});
  if (!d.extrapolated) return;
  char text[240];
  std::snprintf(text, sizeof text,
                "sensor drift (at rest): the Allan deviation at tau = %.4g s is extrapolated "
                "with the fitted noise model (the rest record of %.4g s reaches tau = %.4g s)",
                d.tau_s, noise.record_s, noise.tau_s.empty() ? 0.0 : noise.tau_s.back());
  b.notes.push_back(text);
}

}  // namespace

double studentCoverageFactor(double nu, double confidence) {
  if (!(confidence > 0 && confidence < 1))
    throw Error("studentCoverageFactor(): confidence in (0, 1)");
  nu = std::max(1.0, nu);
  if (nu > 1e7) nu = 1e7;  // the normal limit, to 1e-7
  double lo = 0.0, hi = 1.0;
  while (twoSidedProbability(hi, nu) < confidence) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (twoSidedProbability(mid, nu) < confidence ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double quantisationStep(std::span<const double> values) {
  double step = 0.0;
  for (std::size_t i = 1; i < values.size(); ++i) {
    const double d = std::fabs(values[i] - values[i - 1]);
    if (d > 0 && (step == 0 || d < step)) step = d;
  }
  if (!(step > 0)) return 0.0;
  std::size_t steps = 0, whole = 0;
  for (std::size_t i = 1; i < values.size(); ++i) {
    const double ratio = std::fabs(values[i] - values[i - 1]) / step;
    if (ratio == 0) continue;
    ++steps;
    if (std::fabs(ratio - std::round(ratio)) < 0.01) ++whole;
  }
  // Unquantised data gives a tiny smallest step of which the others are no multiples.
  return steps >= 16 && whole >= 0.99 * static_cast<double>(steps) ? step : 0.0;
}

UncertaintyBudget makeBudget(const AnalysisResult& r, const UncertaintyInputs& in,
                             double confidence) {
  if (!(in.referenceUncertainty_deg >= 0) || !(in.timeUncertainty_s >= 0))
    throw Error("makeBudget(): uncertainties must be non-negative");
  UncertaintyBudget b;
  const double sigma = r.errorRms_deg;
  const double uA = sigma > 0 ? std::sqrt(r.varianceOfVariance_deg4) / (2.0 * sigma) : 0.0;
  b.budget.push_back({"statistical", 'A', uA, std::max(1.0, r.degreesOfFreedom)});
  b.budget.push_back({"reference standard", 'B', in.referenceUncertainty_deg, kTypeBDof});
  const MotionMoments m = motionMoments(r.referencePsd, in.interpolationPassband_hz);
  b.budget.push_back({"timing", 'B', in.timeUncertainty_s * m.rateRms, kTypeBDof});
  // Ripple as a rectangular bound on the motion, plus what the passband leaves out.
  const double ripple =
      in.interpolationPassband_hz > 0 ? kPassbandRipple * m.rms / std::sqrt(3.0) : 0.0;
  b.budget.push_back({"interpolation", 'B', std::hypot(ripple, m.rmsAbove), kTypeBDof});
  b.budget.push_back(
      {"quantisation (reference)", 'B', in.referenceResolution_deg / std::sqrt(12.0), kTypeBDof});
  b.budget.push_back(
      {"quantisation (device)", 'B', in.deviceResolution_deg / std::sqrt(12.0), kTypeBDof});
  if (in.targetReproduction)
    b.budget.push_back(
        {"target reproduction", 'B',
         0.5 * std::fabs(*in.targetReproduction) * std::sqrt(r.coherentVariance_deg2), kTypeBDof});
  if (in.restNoise && r.duration_s > 0) addRestDrift(b, *in.restNoise, r.duration_s);
  b.combined_deg = rootSumOfSquares(b.budget);
  b.effectiveDof = effectiveDof(b.budget, b.combined_deg);
  b.coverageFactor = studentCoverageFactor(b.effectiveDof, confidence);
  b.expanded_deg = b.coverageFactor * b.combined_deg;
  return b;
}

Decision decide(double sigma, double expanded, double tolerance, DecisionRule rule) {
  const double w = rule == DecisionRule::Guarded ? expanded : 0.0;
  if (sigma + w <= tolerance) return Decision::Pass;
  if (sigma - w > tolerance) return Decision::Fail;
  return Decision::NoStatement;
}

std::string decisionName(Decision d) {
  switch (d) {
    case Decision::Pass:
      return "pass";
    case Decision::Fail:
      return "fail";
    case Decision::NoStatement:
      break;
  }
  return "no statement";
}

std::string decisionRuleName(DecisionRule r) {
  return r == DecisionRule::Guarded ? "guarded" : "simple";
}

std::optional<DecisionRule> parseDecisionRule(const std::string& name) {
  if (name == "guarded") return DecisionRule::Guarded;
  if (name == "simple") return DecisionRule::Simple;
  return std::nullopt;
}

}  // namespace rb::dsp
