#pragma once
// Small statistics the method needs: moments and chi-square quantiles.
#include <span>

namespace rb::dsp {

double mean(std::span<const double> x);
// Population variance (divides by N), two-pass: the biased estimate that equals R(0).
double variance(std::span<const double> x);

// Centred values (their mean removed, or residuals of a fit): their sum of squares and the
// number of independent values under an AR(1) model of their correlation, n_eff = n (1 - r1) /
// (1 + r1) with r1 the lag-1 autocorrelation clamped to [0, maxLag1]; at least 1.
struct EffectiveCount {
  double sumSquares = 0.0;
  double count = 1.0;
};
EffectiveCount ar1EffectiveCount(std::span<const double> centred, double maxLag1 = 1.0);

// Regularised lower incomplete gamma P(a, x), a > 0, x >= 0.
double regularizedGammaP(double a, double x);
// Quantile of the chi-square distribution with nu > 0 (real) degrees of freedom, 0 < p < 1.
double chiSquareQuantile(double nu, double p);

}  // namespace rb::dsp
