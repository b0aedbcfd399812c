#include "noise/deviations.h"

#include <cmath>
#include <string>

#include "dsp/error.h"

namespace rb::noise {
namespace {

struct Name {
  Deviation d;
  const char* text;
};
constexpr Name kNames[] = {{Deviation::Adev, "adev"},    {Deviation::Oadev, "oadev"},
                           {Deviation::Mdev, "mdev"},    {Deviation::Tdev, "tdev"},
                           {Deviation::Hdev, "hdev"},    {Deviation::Ohdev, "ohdev"},
                           {Deviation::Totdev, "totdev"}};

// Second difference x[i+2m] - 2x[i+m] + x[i].
double second(std::span<const double> x, std::size_t i, std::size_t m) {
  return x[i + 2 * m] - 2.0 * x[i + m] + x[i];
}
// Third difference x[i+3m] - 3x[i+2m] + 3x[i+m] - x[i].
double third(std::span<const double> x, std::size_t i, std::size_t m) {
  return x[i + 3 * m] - 3.0 * x[i + 2 * m] + 3.0 * x[i + m] - x[i];
}

// The mean square of a difference of order `order` (2: Allan, 3: Hadamard) over starts i = 0,
// stride, 2 stride, ..., divided by `scale` tau^2 (2 for AVAR, 6 for HVAR).
template <class Difference>
DeviationValue differenceDeviation(std::span<const double> x, double tau, std::size_t m,
                                   std::size_t stride, std::size_t order, long double scale,
                                   Difference difference) {
  long double sum = 0;
  long n = 0;
  for (std::size_t i = 0; i + order * m < x.size(); i += stride, ++n) {
    const double d = difference(x, i, m);
    sum += static_cast<long double>(d) * d;
  }
  return {std::sqrt(static_cast<double>(sum / (scale * tau * tau * n))), n};
}

DeviationValue allan(std::span<const double> x, double tau, std::size_t m, std::size_t stride) {
  return differenceDeviation(x, tau, m, stride, 2, 2.0L, second);
}

DeviationValue hadamard(std::span<const double> x, double tau, std::size_t m, std::size_t stride) {
  return differenceDeviation(x, tau, m, stride, 3, 6.0L, third);
}

// MVAR: the second differences averaged over m consecutive starts, as a running sum.
DeviationValue modified(std::span<const double> x, double tau, std::size_t m) {
  const std::size_t terms = x.size() - 3 * m + 1;
  long double inner = 0;
  for (std::size_t i = 0; i < m; ++i) inner += second(x, i, m);
  long double sum = inner * inner;
  for (std::size_t j = 1; j < terms; ++j) {
    inner += second(x, j + m - 1, m) - second(x, j - 1, m);
    sum += inner * inner;
  }
  const long double mm = static_cast<long double>(m) * m;
  return {std::sqrt(static_cast<double>(sum / (2.0L * mm * tau * tau * terms))),
          static_cast<long>(terms)};
}

// TOTVAR: the phase record extended at both ends by odd reflection (SP 1065 eq. 25).
DeviationValue total(std::span<const double> x, double tau, std::size_t m) {
  const long last = static_cast<long>(x.size()) - 1;
  auto at = [&](long k) {
    if (k < 0) return 2.0 * x[0] - x[static_cast<std::size_t>(-k)];
    if (k > last)
      return 2.0 * x[static_cast<std::size_t>(last)] - x[static_cast<std::size_t>(2 * last - k)];
    return x[static_cast<std::size_t>(k)];
  };
  const long lm = static_cast<long>(m);
  long double sum = 0;
  for (long i = 1; i < last; ++i) {
    const double d = at(i - lm) - 2.0 * x[static_cast<std::size_t>(i)] + at(i + lm);
    sum += static_cast<long double>(d) * d;
  }
  const long n = last - 1;
  return {std::sqrt(static_cast<double>(sum / (2.0L * tau * tau * n))), n};
}

std::size_t phasePointsNeeded(Deviation d, std::size_t m) {
  switch (d) {
    case Deviation::Adev:
    case Deviation::Oadev:
      return 2 * m + 1;
    case Deviation::Mdev:
    case Deviation::Tdev:
    case Deviation::Hdev:
    case Deviation::Ohdev:
      return 3 * m + 1;
    case Deviation::Totdev:
      return 2 * m + 1;
  }
  return 0;
}

}  // namespace

Deviation deviationFromName(std::string_view name) {
  for (const auto& n : kNames)
    if (name == n.text) return n.d;
  throw Error("deviation '" + std::string(name) +
              "' is not one of adev, oadev, mdev, tdev, hdev, ohdev, totdev");
}

const char* deviationName(Deviation d) {
  for (const auto& n : kNames)
    if (n.d == d) return n.text;
  return "?";
}

std::vector<double> frequencyToPhase(std::span<const double> y, double tau0) {
  std::vector<double> x(y.size() + 1);
  long double sum = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    sum += y[i];
    x[i + 1] = static_cast<double>(sum * tau0);
  }
  return x;
}

DeviationValue deviation(Deviation d, std::span<const double> x, double tau0, int m) {
  if (m < 1) throw Error(std::string(deviationName(d)) + ": the averaging factor must be >= 1");
  if (!(tau0 > 0) || !std::isfinite(tau0))
    throw Error(std::string(deviationName(d)) + ": the sample interval must be positive");
  const auto um = static_cast<std::size_t>(m);
  if (x.size() < phasePointsNeeded(d, um))
    throw Error(std::string(deviationName(d)) + ": " + std::to_string(x.size()) +
                " phase points are too few for an averaging factor of " + std::to_string(m));
  const double tau = m * tau0;
  switch (d) {
    case Deviation::Adev:
      return allan(x, tau, um, um);
    case Deviation::Oadev:
      return allan(x, tau, um, 1);
    case Deviation::Mdev:
      return modified(x, tau, um);
    case Deviation::Tdev: {
      auto v = modified(x, tau, um);
      v.sigma *= tau / std::sqrt(3.0);
      return v;
    }
    case Deviation::Hdev:
      return hadamard(x, tau, um, um);
    case Deviation::Ohdev:
      return hadamard(x, tau, um, 1);
    case Deviation::Totdev:
      return total(x, tau, um);
  }
  return {};
}

int maxAveragingFactor(Deviation d, std::size_t phasePoints) {
  if (phasePoints < 2) return 0;
  const std::size_t span = phasePoints - 1;
  switch (d) {
    case Deviation::Adev:
    case Deviation::Hdev:
      return static_cast<int>(span / 5);
    case Deviation::Totdev:
      return static_cast<int>(span / 2);
    default:
      return static_cast<int>(span / 4);
  }
}

std::vector<int> averagingFactors(TauSet set, Deviation d, std::size_t phasePoints) {
  const int limit = maxAveragingFactor(d, phasePoints);
  std::vector<int> m;
  if (set == TauSet::All) {
    for (int k = 1; k <= limit; ++k) m.push_back(k);
  } else if (set == TauSet::Octave) {
    for (long k = 1; k <= limit; k *= 2) m.push_back(static_cast<int>(k));
  } else {
    for (long decade = 1; decade <= limit; decade *= 10)
      for (long step : {1L, 2L, 4L})
        if (step * decade <= limit) m.push_back(static_cast<int>(step * decade));
  }
  return m;
}

}  // namespace rb::noise
