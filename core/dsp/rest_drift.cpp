// The budget's "sensor drift (at rest)" component (uncertainty.h, docs/method.md "Budget").
#include <cmath>
#include <numbers>

#include "dsp/error.h"
#include "dsp/uncertainty.h"

namespace rb::dsp {

double restNoiseModelSigma(const RestNoise& n, double tau) {
  const double flicker = 2.0 * std::numbers::ln2 / std::numbers::pi;
  return std::sqrt(n.white * n.white / tau + flicker * n.biasInstability * n.biasInstability +
                   n.randomWalk * n.randomWalk * tau / 3.0);
}

RestDrift restDrift(const RestNoise& n, double duration_s) {
  if (n.tau_s.empty() || n.tau_s.size() != n.sigma_deg.size())
    throw Error("restDrift(): the rest noise holds no deviations");
  if (!(duration_s > 0.0) || !std::isfinite(duration_s))
    throw Error("restDrift(): the record's duration must be positive");
  RestDrift d;
  d.tau_s = duration_s / 2.0;
  const auto& tau = n.tau_s;
  const auto& sigma = n.sigma_deg;
  if (d.tau_s < tau.front() || d.tau_s > tau.back()) {
    d.u_deg = restNoiseModelSigma(n, d.tau_s);
    d.extrapolated = true;
    return d;
  }
  std::size_t k = 1;
  while (k < tau.size() && tau[k] < d.tau_s) ++k;
  if (k == tau.size() || tau[k] == tau[k - 1] || !(sigma[k] > 0) || !(sigma[k - 1] > 0)) {
    d.u_deg = sigma[std::min(k, tau.size() - 1)];
    return d;
  }
  // A straight line in log sigma against log tau: the noise's power law between the two taus.
  const double w = std::log(d.tau_s / tau[k - 1]) / std::log(tau[k] / tau[k - 1]);
  d.u_deg = std::exp((1.0 - w) * std::log(sigma[k - 1]) + w * std::log(sigma[k]));
  return d;
}

}  // namespace rb::dsp
