#include "dsp/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dsp/error.h"

namespace rb::dsp {

double mean(std::span<const double> x) {
  if (x.empty()) return 0.0;
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double variance(std::span<const double> x) {
  if (x.empty()) return 0.0;
  const double m = mean(x);
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size());
}

namespace {

// Series for P(a, x), good for x < a + 1.
double gammaPSeries(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < 10000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::fabs(term) < std::fabs(sum) * 1e-16) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Continued fraction (modified Lentz) for Q(a, x) = 1 - P(a, x), good for x >= a + 1.
double gammaQContinuedFraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < 1e-16) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double regularizedGammaP(double a, double x) {
  if (!(a > 0) || x < 0) throw Error("regularizedGammaP(): needs a > 0 and x >= 0");
  if (x == 0) return 0.0;
  return x < a + 1.0 ? gammaPSeries(a, x) : 1.0 - gammaQContinuedFraction(a, x);
}

double chiSquareQuantile(double nu, double p) {
  if (!(nu > 0)) throw Error("chiSquareQuantile(): degrees of freedom must be positive");
  if (!(p > 0 && p < 1)) throw Error("chiSquareQuantile(): probability must be in (0, 1)");
  // Bracket by doubling, then bisect on the exact CDF (robust for any real nu).
  const double a = nu / 2.0;
  double lo = 0.0, hi = std::max(1.0, nu);
  while (regularizedGammaP(a, hi / 2.0) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (regularizedGammaP(a, mid / 2.0) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

EffectiveCount ar1EffectiveCount(std::span<const double> e, double maxLag1) {
  double s2 = 0.0, c1 = 0.0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    s2 += e[k] * e[k];
    if (k > 0) c1 += e[k] * e[k - 1];
  }
  const double r1 = s2 > 0 ? std::clamp(c1 / s2, 0.0, maxLag1) : 0.0;
  const double n = static_cast<double>(e.size());
  return {s2, std::max(1.0, n * (1.0 - r1) / (1.0 + r1))};
}

}  // namespace rb::dsp
