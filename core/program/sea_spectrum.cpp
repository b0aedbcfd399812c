#include "program/sea_spectrum.h"

#include <cmath>
#include <numbers>

#include "dsp/error.h"

namespace rb::program {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void validate(const SeaState& s) {
  if (!(s.significantHeight_m > 0.0) || !std::isfinite(s.significantHeight_m))
    throw Error("SeaSpectrum(): significant wave height Hs must be positive");
  if (!(s.peakPeriod_s > 0.0) || !std::isfinite(s.peakPeriod_s))
    throw Error("SeaSpectrum(): peak period Tp must be positive");
  if (s.model == SeaModel::Jonswap && !(s.gamma >= 1.0 && s.gamma <= 10.0))
    throw Error("SeaSpectrum(): JONSWAP peak enhancement gamma must be within 1..10");
}

// Simpson's rule over [a, b] with an even number of intervals.
template <class F>
double simpson(F f, double a, double b, int intervals) {
  const double h = (b - a) / intervals;
  double sum = f(a) + f(b);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

}  // namespace

double pmPeakPeriodFromZeroCrossing(double tz_s) {
  if (!(tz_s > 0.0)) throw Error("pmPeakPeriodFromZeroCrossing(): Tz must be positive");
  // m2/m0 = omega_p^2 (5/4)^(1/2) Gamma(1/2) for PM, so Tz = Tp / (5/4 pi)^(1/4).
  return tz_s * std::pow(1.25 * std::numbers::pi, 0.25);
}

SeaSpectrum::SeaSpectrum(const SeaState& state) : state_(state) {
  validate(state_);
  if (state_.model == SeaModel::PiersonMoskowitz) return;
  // Shape over [0.05 fp, 50 fp]: below, exp(-5/4 20^4) vanishes; above, the tail is < 1e-7 m0.
  const double fp = 1.0 / state_.peakPeriod_s;
  const double area = simpson([this](double f) { return shape(f); }, 0.05 * fp, 50.0 * fp, 40000);
  norm_ = state_.significantHeight_m * state_.significantHeight_m / 16.0 / area;
}

double SeaSpectrum::shape(double f) const {
  if (!(f > 0.0)) return 0.0;
  const double w = kTwoPi * f, wp = kTwoPi / state_.peakPeriod_s;
  const double hs2 = state_.significantHeight_m * state_.significantHeight_m;
  const double ratio4 = std::pow(wp / w, 4.0);
  double s = 5.0 / 16.0 * hs2 * ratio4 / w * std::exp(-1.25 * ratio4);
  if (state_.model == SeaModel::Jonswap) {
    const double sigma = w <= wp ? 0.07 : 0.09;
    const double d = (w - wp) / (sigma * wp);
    s *= std::pow(state_.gamma, std::exp(-0.5 * d * d));
  }
  return kTwoPi * s;  // m^2 s/rad -> m^2/Hz
}

double SeaSpectrum::density(double f) const {
  return norm_ * shape(f);
}

}  // namespace rb::program
