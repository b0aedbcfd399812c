#pragma once
// Small statistics the method needs: moments and chi-square quantiles.
#include <span>

namespace rb::dsp {

double mean(std::span<const double> x);
// Population variance (divides by N), two-pass: the biased estimate that equals R(0).
double variance(std::span<const double> x);

// Regularised lower incomplete gamma P(a, x), a > 0, x >= 0.
double regularizedGammaP(double a, double x);
// Quantile of the chi-square distribution with nu > 0 (real) degrees of freedom, 0 < p < 1.
double chiSquareQuantile(double nu, double p);

}  // namespace rb::dsp
