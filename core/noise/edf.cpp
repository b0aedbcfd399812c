#include "noise/edf.h"

#include <array>
#include <cmath>
#include <limits>

#include "dsp/error.h"
#include "dsp/statistics.h"

namespace rb::noise {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kJMax = 100;

// Greenhall's sw(t, alpha): the generalised autocovariance of the noise (eq. 7).
double sw(double t, int alpha) {
  const double a = std::fabs(t);
  switch (alpha) {
    case 2:
      return -a;
    case 1:
      return t == 0 ? 0.0 : t * t * std::log(a);
    case 0:
      return a * a * a;
    case -1:
      return t == 0 ? 0.0 : std::pow(t, 4) * std::log(a);
    case -2:
      return std::pow(a, 5);
    case -3:
      return t == 0 ? 0.0 : std::pow(t, 6) * std::log(a);
    case -4:
      return std::pow(a, 7);
    default:
      throw Error("edf: noise type alpha = " + std::to_string(alpha) + " is outside +2..-4");
  }
}

// sx: the filter of the frequency average (eq. 8); F = infinity is the limit of large m.
double sx(double t, double f, int alpha) {
  if (std::isinf(f)) return sw(t, alpha + 2);
  return f * f * (2.0 * sw(t, alpha) - sw(t - 1.0 / f, alpha) - sw(t + 1.0 / f, alpha));
}

// sz: the d-th difference (eq. 9), binomial weights.
double sz(double t, double f, int alpha, int d) {
  static const std::array<std::array<double, 4>, 3> kWeights = {
      {{2, -1, 0, 0}, {6, -4, 1, 0}, {20, -15, 6, -1}}};
  const auto& w = kWeights[static_cast<std::size_t>(d - 1)];
  double s = w[0] * sx(t, f, alpha);
  for (int k = 1; k <= d; ++k)
    s += w[static_cast<std::size_t>(k)] * (sx(t - k, f, alpha) + sx(t + k, f, alpha));
  return s;
}

// The basic sum (eq. 10).
double basicSum(double j, double mCount, double s, double f, int alpha, int d) {
  double sum = std::pow(sz(0, f, alpha, d), 2);
  sum += (1.0 - j / mCount) * std::pow(sz(j / s, f, alpha, d), 2);
  for (int k = 1; k < static_cast<int>(j); ++k)
    sum += 2.0 * (1.0 - k / mCount) * std::pow(sz(k / s, f, alpha, d), 2);
  return sum;
}

struct Pair {
  double a0, a1;
};
// Greenhall & Riley tables, rows alpha = +2 ... -4, columns d = 1, 2, 3 (NaN: not defined).
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const Pair kTable1[7][3] = {  // modified variances
    {{2.0 / 3, 1.0 / 3}, {7.0 / 9, 0.5}, {22.0 / 25, 2.0 / 3}},
    {{0.840, 0.345}, {0.997, 0.616}, {1.141, 0.843}},
    {{1.079, 0.368}, {1.033, 0.607}, {1.184, 0.848}},
    {{kNaN, kNaN}, {1.048, 0.534}, {1.180, 0.816}},
    {{kNaN, kNaN}, {1.302, 0.535}, {1.175, 0.777}},
    {{kNaN, kNaN}, {kNaN, kNaN}, {1.194, 0.703}},
    {{kNaN, kNaN}, {kNaN, kNaN}, {1.489, 0.702}}};
const Pair kTable2[7][3] = {  // unmodified variances
    {{1.5, 0.5}, {35.0 / 18, 1.0}, {231.0 / 100, 1.5}},
    {{78.6, 25.2}, {790.0, 410.0}, {9950.0, 6520.0}},
    {{2.0 / 3, 1.0 / 6}, {2.0 / 3, 1.0 / 3}, {7.0 / 9, 0.5}},
    {{kNaN, kNaN}, {0.852, 0.375}, {0.997, 0.617}},
    {{kNaN, kNaN}, {1.079, 0.368}, {1.033, 0.607}},
    {{kNaN, kNaN}, {kNaN, kNaN}, {1.053, 0.553}},
    {{kNaN, kNaN}, {kNaN, kNaN}, {1.302, 0.535}}};
const Pair kTable3[3] = {{6.0, 4.0}, {15.23, 12.0}, {47.8, 40.0}};  // alpha = +1

Pair table(const Pair t[7][3], int alpha, int d) {
  const Pair p = t[2 - alpha][d - 1];
  if (std::isnan(p.a0)) throw Error("edf: no table entry for alpha " + std::to_string(alpha));
  return p;
}

double binomial(int n, int k) {
  return std::tgamma(n + 1.0) / (std::tgamma(k + 1.0) * std::tgamma(n - k + 1.0));
}

// Greenhall & Riley's EDF for a d-th difference variance: F = 1 modified, F = m unmodified;
// S = m overlapping, S = 1 not.
double greenhall(int alpha, int d, int m, double n, bool overlapping, bool modifiedVariance) {
  if (alpha + 2 * d <= 1)
    throw Error("edf: noise type alpha = " + std::to_string(alpha) +
                " is too divergent for this deviation");
  const double f = modifiedVariance ? 1.0 : m;
  const double s = overlapping ? m : 1.0;
  const double l = m / f + m * d;
  const double mCount = 1.0 + std::floor(s * (n - l) / m);
  if (mCount < 1) throw Error("edf: the record is too short for m = " + std::to_string(m));
  const double j = std::min(mCount, (d + 1.0) * s);
  const double r = mCount / s;
  auto direct = [&](double ff, double jj, double mm, double ss) {
    return std::pow(sz(0, ff, alpha, d), 2) * mm / basicSum(jj, mm, ss, ff, alpha, d);
  };
  if (modifiedVariance) {
    if (j <= kJMax) return direct(1.0, j, mCount, s);
    if (r > d + 1) {
      const Pair p = table(kTable1, alpha, d);
      return r / (p.a0 - p.a1 / r);
    }
    return direct(1.0, kJMax, kJMax, kJMax / r);
  }
  if (alpha <= 0) {
    if (j <= kJMax)
      return direct(m * (d + 1) <= kJMax ? static_cast<double>(m) : kInf, j, mCount, s);
    if (r > d + 1) {
      const Pair p = table(kTable2, alpha, d);
      return r / (p.a0 - p.a1 / r);
    }
    return direct(kInf, kJMax, kJMax, kJMax / r);
  }
  if (alpha == 1) {
    if (j <= kJMax) return direct(m, j, mCount, s);
    const Pair b = kTable3[d - 1];
    const double scale = std::pow(b.a0 + b.a1 * std::log(static_cast<double>(m)), 2);
    if (r > d + 1) {
      const Pair p = table(kTable2, alpha, d);
      return scale * r / (p.a0 - p.a1 / r);
    }
    const double mp = kJMax / r;
    return scale * kJMax / basicSum(kJMax, kJMax, mp, mp, 1, d);
  }
  // alpha = +2, unmodified: closed form for K = ceil(r) > d.
  if (std::ceil(r) <= d) throw Error("edf: too few terms for white phase noise at this m");
  const double a0 = binomial(4 * d, 2 * d) / std::pow(binomial(2 * d, d), 2);
  const double a1 = d / 2.0;
  return mCount / (a0 - a1 / r);
}

// SP 1065 table 5, for the noises the TOTDEV table does not cover.
double simpleEdf(int alpha, double n, double m) {
  switch (alpha) {
    case 2:
      return (n + 1) * (n - 2 * m) / (2 * (n - m));
    case 1:
      return std::exp(std::sqrt(std::log((n - 1) / (2 * m)) * std::log((2 * m + 1) * (n - 1) / 4)));
    case 0:
      return (3 * (n - 1) / (2 * m) - 2 * (n - 2) / n) * (4 * m * m / (4 * m * m + 5));
    case -1:
      return m == 1 ? 2 * (n - 2) / (2.3 * n - 4.9) : 5 * n * n / (4 * m * (n + 3 * m));
    case -2:
      return (n - 2) / (m * (n - 3) * (n - 3)) * ((n - 1) * (n - 1) - 3 * m * (n - 1) + 4 * m * m);
    default:
      return n - 1;
  }
}

double totdevEdf(int alpha, double n, double m) {
  static const Pair kTotdev[3] = {{1.50, 0.0}, {1.17, 0.22}, {0.93, 0.36}};  // alpha 0, -1, -2
  if (alpha <= 0 && alpha >= -2) {
    const Pair p = kTotdev[-alpha];
    return p.a0 * n / m - p.a1;
  }
  return simpleEdf(alpha, n, m);
}

}  // namespace

double equivalentDegreesOfFreedom(Deviation d, int alpha, int m, std::size_t phasePoints) {
  const double n = static_cast<double>(phasePoints);
  switch (d) {
    case Deviation::Adev:
      return greenhall(alpha, 2, m, n, false, false);
    case Deviation::Oadev:
      return greenhall(alpha, 2, m, n, true, false);
    case Deviation::Mdev:
    case Deviation::Tdev:
      return greenhall(alpha, 2, m, n, true, true);
    case Deviation::Hdev:
      return greenhall(alpha, 3, m, n, false, false);
    case Deviation::Ohdev:
      return greenhall(alpha, 3, m, n, true, false);
    case Deviation::Totdev:
      return totdevEdf(alpha, n, m);
  }
  return 0;
}

Interval chiSquareInterval(double sigma, double edf, double confidence) {
  if (!(edf > 0)) return {kNaN, kNaN};
  const double tail = 0.5 * (1.0 - confidence);
  const double lowQ = dsp::chiSquareQuantile(edf, tail);
  const double highQ = dsp::chiSquareQuantile(edf, 1.0 - tail);
  return {sigma * std::sqrt(edf / highQ), sigma * std::sqrt(edf / lowQ)};
}

}  // namespace rb::noise
