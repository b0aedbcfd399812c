#include "noise/noise_id.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "noise/deviations.h"

namespace rb::noise {
namespace {

constexpr std::size_t kMinAcfPoints = 30;  // Riley & Greenhall: fewer points, use B1

std::vector<double> detrend(std::vector<double> v, int degree) {
  const auto n = static_cast<Eigen::Index>(v.size());
  Eigen::MatrixXd a(n, degree + 1);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = (static_cast<double>(i) - 0.5 * static_cast<double>(n - 1)) /
                     std::max<double>(1.0, static_cast<double>(n));
    for (int p = 0; p <= degree; ++p) a(i, p) = std::pow(t, p);
    b(i) = v[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  const Eigen::VectorXd r = b - a * c;
  for (Eigen::Index i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = r(i);
  return v;
}

double lag1Autocorrelation(const std::vector<double>& z) {
  double mean = 0;
  for (double v : z) mean += v;
  mean /= static_cast<double>(z.size());
  double num = 0, den = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    den += (z[i] - mean) * (z[i] - mean);
    if (i + 1 < z.size()) num += (z[i] - mean) * (z[i + 1] - mean);
  }
  return den > 0 ? num / den : 0.0;
}

// The series the lag-1 ACF looks at: m-averages of frequency data (linear drift removed), or
// phase decimated by m (quadratic removed).
std::vector<double> acfSeries(std::span<const double> data, DataKind kind, int m) {
  const auto um = static_cast<std::size_t>(m);
  std::vector<double> z;
  if (kind == DataKind::Frequency) {
    for (std::size_t i = 0; i + um <= data.size(); i += um) {
      double s = 0;
      for (std::size_t k = 0; k < um; ++k) s += data[i + k];
      z.push_back(s / m);
    }
    return detrend(std::move(z), 1);
  }
  for (std::size_t i = 0; i < data.size(); i += um) z.push_back(data[i]);
  return detrend(std::move(z), 2);
}

NoiseId byLag1Acf(std::vector<double> z, DataKind kind, int maxDifferences) {
  const int phaseShift = kind == DataKind::Phase ? 2 : 0;
  for (int d = 0;; ++d) {
    const double r1 = lag1Autocorrelation(z);
    const double delta = r1 / (1.0 + r1);
    if (delta < 0.25 || d >= maxDifferences) {
      NoiseId id;
      id.alphaEstimate = -2.0 * (delta + d) + phaseShift;
      id.alpha = static_cast<int>(-std::nearbyint(2.0 * delta)) - 2 * d + phaseShift;
      id.method = NoiseIdMethod::Lag1Acf;
      return id;
    }
    for (std::size_t i = 0; i + 1 < z.size(); ++i) z[i] = z[i + 1] - z[i];
    z.pop_back();
  }
}

// Barnes' B1 for N averages and bias exponent mu (Riley, SP 1065 section 5.6).
double b1Theory(double n, int mu) {
  if (mu == 2) return n * (n + 1.0) / 6.0;
  if (mu == 1) return n / 2.0;
  if (mu == 0) return n * std::log(n) / (2.0 * (n - 1.0) * std::log(2.0));
  if (mu == -1) return 1.0;
  if (mu == -2) return (n * n - 1.0) / (1.5 * n * (n - 1.0));
  return n * (1.0 - std::pow(n, mu)) / (2.0 * (n - 1.0) * (1.0 - std::pow(2.0, mu)));
}

int muOfAlpha(int alpha) {
  return alpha >= 1 ? -2 : -alpha - 1;
}

// R(n) = MVAR/AVAR: 1/m for white PM, a constant ratio for flicker PM (f_h = 1/(2 tau0)).
int whiteOrFlickerPhase(std::span<const double> phase, double tau0, int m) {
  const double oa = deviation(Deviation::Oadev, phase, tau0, m).sigma;
  const double md = deviation(Deviation::Mdev, phase, tau0, m).sigma;
  const double rn = (md * md) / (oa * oa);
  const double pi2 = std::numbers::pi * std::numbers::pi;
  const double avarFlicker = (1.038 + 3.0 * std::log(std::numbers::pi * m)) / (4.0 * pi2);
  const double mvarFlicker = 3.0 * std::log(256.0 / 27.0) / (8.0 * pi2);
  const double white = 1.0 / m, flicker = mvarFlicker / avarFlicker;
  return std::fabs(std::log(rn / white)) < std::fabs(std::log(rn / flicker)) ? 2 : 1;
}

NoiseId byB1(std::span<const double> phase, double tau0, int m, int maxDifferences) {
  NoiseId id;
  id.method = NoiseIdMethod::B1;
  id.alphaEstimate = std::numeric_limits<double>::quiet_NaN();
  const auto um = static_cast<std::size_t>(m);
  std::vector<double> avg;  // m-averaged frequency
  for (std::size_t i = 0; i + um < phase.size(); i += um)
    avg.push_back((phase[i + um] - phase[i]) / (m * tau0));
  const double n = static_cast<double>(avg.size());
  if (avg.size() < 3) return id;  // nothing to tell: white FM
  double mean = 0;
  for (double v : avg) mean += v;
  mean /= n;
  double var = 0, avar = 0;
  for (std::size_t i = 0; i < avg.size(); ++i) {
    var += (avg[i] - mean) * (avg[i] - mean);
    if (i + 1 < avg.size()) avar += (avg[i + 1] - avg[i]) * (avg[i + 1] - avg[i]);
  }
  var /= n - 1.0;
  avar /= 2.0 * (n - 1.0);
  const double b1 = avar > 0 ? var / avar : 1.0;
  const int lowest = maxDifferences >= 3 ? -4 : -2;
  int alpha = 1;  // walk from the PM noises (mu = -2) down, as long as B1 is above the boundary
  while (alpha > lowest) {
    const double here = b1Theory(n, muOfAlpha(alpha)), below = b1Theory(n, muOfAlpha(alpha - 1));
    if (b1 < std::sqrt(here * below)) break;
    --alpha;
  }
  id.alpha = alpha == 1 ? whiteOrFlickerPhase(phase, tau0, m) : alpha;
  return id;
}

}  // namespace

NoiseId identifyNoise(std::span<const double> data, DataKind kind, std::span<const double> phase,
                      double tau0, int m, int maxDifferences) {
  auto z = acfSeries(data, kind, m);
  if (z.size() >= kMinAcfPoints) return byLag1Acf(std::move(z), kind, maxDifferences);
  return byB1(phase, tau0, m, maxDifferences);
}

const char* noiseIdMethodName(NoiseIdMethod m) {
  switch (m) {
    case NoiseIdMethod::Lag1Acf:
      return "lag1_acf";
    case NoiseIdMethod::B1:
      return "b1";
    case NoiseIdMethod::Given:
      return "given";
  }
  return "?";
}

}  // namespace rb::noise
