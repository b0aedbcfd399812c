#include "noise/stability.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "dsp/error.h"
#include "noise/edf.h"

namespace rb::noise {
namespace {

constexpr std::size_t kMinSamples = 16;

int maxDifferencesOf(Deviation d) {
  return d == Deviation::Hdev || d == Deviation::Ohdev ? 3 : 2;
}

void checkInput(const std::vector<double>& data, const StabilityOptions& o) {
  if (data.size() < kMinSamples)
    throw Error("allan: " + std::to_string(data.size()) + " samples are too few (at least " +
                std::to_string(kMinSamples) + " are needed)");
  for (std::size_t i = 0; i < data.size(); ++i)
    if (!std::isfinite(data[i]))
      throw Error("allan: sample " + std::to_string(i + 1) + " is not a finite number");
  if (o.fixedAlpha && (*o.fixedAlpha > 2 || *o.fixedAlpha < -4))
    throw Error("allan: the noise type alpha must be between +2 and -4");
  if (!(o.tau0_s > 0) || !std::isfinite(o.tau0_s))
    throw Error("allan: the sample interval must be a positive number of seconds");
}

StabilityPoint pointAt(const std::vector<double>& data, const std::vector<double>& phase,
                       const StabilityOptions& o, int m) {
  StabilityPoint p;
  p.m = m;
  p.tau_s = m * o.tau0_s;
  const auto v = deviation(o.deviation, phase, o.tau0_s, m);
  p.sigma = v.sigma;
  p.n = v.n;
  if (o.fixedAlpha) {
    p.alpha = *o.fixedAlpha;
    p.noiseId = NoiseIdMethod::Given;
  } else {
    const auto id = identifyNoise(data, o.data, phase, o.tau0_s, m, maxDifferencesOf(o.deviation));
    p.alpha = id.alpha;
    p.noiseId = id.method;
  }
  p.lower = p.upper = std::numeric_limits<double>::quiet_NaN();
  try {
    p.edf = equivalentDegreesOfFreedom(o.deviation, p.alpha, m, phase.size());
    const auto ci = chiSquareInterval(p.sigma, p.edf, o.confidence);
    p.lower = ci.lower;
    p.upper = ci.upper;
  } catch (const Error&) {
    p.edf = std::numeric_limits<double>::quiet_NaN();  // no interval at this tau
  }
  return p;
}

// Best non-negative weighted fit of y = c0/tau + c1 + c2 tau over the subsets of terms.
Eigen::Vector3d nonNegativeFit(const Eigen::MatrixXd& a, const Eigen::VectorXd& y,
                               const Eigen::VectorXd& w) {
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double bestCost = std::numeric_limits<double>::infinity();
  for (int mask = 1; mask < 8; ++mask) {
    std::vector<int> cols;
    for (int c = 0; c < 3; ++c)
      if (mask & (1 << c)) cols.push_back(c);
    if (static_cast<Eigen::Index>(cols.size()) > y.size()) continue;
    Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t k = 0; k < cols.size(); ++k)
      sub.col(static_cast<Eigen::Index>(k)) = a.col(cols[k]);
    const Eigen::VectorXd sw = w.cwiseSqrt();
    const Eigen::VectorXd c =
        (sw.asDiagonal() * sub).colPivHouseholderQr().solve(sw.asDiagonal() * y);
    if ((c.array() < 0).any()) continue;
    Eigen::Vector3d full = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < cols.size(); ++k) full(cols[k]) = c(static_cast<Eigen::Index>(k));
    const double cost = (w.array() * (a * full - y).array().square()).sum();
    if (cost < bestCost) {
      bestCost = cost;
      best = full;
    }
  }
  return best;
}

}  // namespace

NoiseModel fitNoiseModel(const std::vector<StabilityPoint>& points) {
  NoiseModel model;
  std::vector<const StabilityPoint*> used;
  for (const auto& p : points)
    if (p.sigma > 0 && std::isfinite(p.edf) && p.edf > 0) used.push_back(&p);
  if (used.empty()) return model;
  const auto rows = static_cast<Eigen::Index>(used.size());
  Eigen::MatrixXd a(rows, 3);
  Eigen::VectorXd y(rows), w(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const auto& p = *used[static_cast<std::size_t>(i)];
    const double var = p.sigma * p.sigma;
    a(i, 0) = 1.0 / p.tau_s;
    a(i, 1) = 1.0;
    a(i, 2) = p.tau_s;
    y(i) = var;
    w(i) = p.edf / (2.0 * var * var);
  }
  // Weights from the fitted model, not from the estimates themselves (weighting by 1/sigma^4 of
  // each estimate favours the estimates that came out low): iterate from the data's weights.
  Eigen::Vector3d c = nonNegativeFit(a, y, w);
  for (int iteration = 0; iteration < 4; ++iteration) {
    const Eigen::VectorXd fitted = a * c;
    for (Eigen::Index i = 0; i < rows; ++i)
      if (fitted(i) > 0)
        w(i) = used[static_cast<std::size_t>(i)]->edf / (2.0 * fitted(i) * fitted(i));
    c = nonNegativeFit(a, y, w);
  }
  const double flickerFactor = 2.0 * std::numbers::ln2 / std::numbers::pi;
  if (c(0) > 0) model.white = std::sqrt(c(0));
  if (c(1) > 0) model.biasInstability = std::sqrt(c(1) / flickerFactor);
  if (c(2) > 0) model.randomWalk = std::sqrt(3.0 * c(2));
  const auto* lowest = used.front();
  for (const auto* p : used)
    if (p->sigma < lowest->sigma) lowest = p;
  model.biasInstabilityTau_s = lowest->tau_s;
  model.minimumSigma = lowest->sigma;
  model.pointsFitted = used.size();
  return model;
}

StabilityResult analyzeStability(const std::vector<double>& data, const StabilityOptions& o) {
  checkInput(data, o);
  StabilityResult r;
  r.samples = data.size();
  const std::vector<double> phase =
      o.data == DataKind::Frequency ? frequencyToPhase(data, o.tau0_s) : data;
  for (int m : averagingFactors(o.taus, o.deviation, phase.size()))
    r.points.push_back(pointAt(data, phase, o, m));
  if (r.points.empty()) throw Error("allan: the record is too short for any averaging time");
  r.model = fitNoiseModel(r.points);
  return r;
}

}  // namespace rb::noise
