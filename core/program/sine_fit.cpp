#include "program/sine_fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "dsp/error.h"

namespace rb::program {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Span {
  std::size_t first = 0, count = 0;
};

struct LeastSquares {
  Eigen::VectorXd coefficients, residual;
};

// Columns: sin, cos per frequency, then the offset and (optionally) the drift about the middle.
LeastSquares solve(const dsp::UniformSeries& x, Span span, std::span<const double> f, bool drift) {
  const auto rows = static_cast<Eigen::Index>(span.count);
  const auto cols = static_cast<Eigen::Index>(2 * f.size() + (drift ? 2 : 1));
  Eigen::MatrixXd a(rows, cols);
  Eigen::VectorXd b(rows);
  const double tMid =
      (static_cast<double>(span.first) + 0.5 * static_cast<double>(span.count - 1)) / x.rate_hz;
  for (Eigen::Index r = 0; r < rows; ++r) {
    const std::size_t i = span.first + static_cast<std::size_t>(r);
    const double t = static_cast<double>(i) / x.rate_hz;
    for (std::size_t k = 0; k < f.size(); ++k) {
      const double arg = kTwoPi * f[k] * t;
      a(r, static_cast<Eigen::Index>(2 * k)) = std::sin(arg);
      a(r, static_cast<Eigen::Index>(2 * k + 1)) = std::cos(arg);
    }
    a(r, static_cast<Eigen::Index>(2 * f.size())) = 1.0;
    if (drift) a(r, cols - 1) = t - tMid;
    b(r) = x.value[i];
  }
  LeastSquares out;
  out.coefficients = a.colPivHouseholderQr().solve(b);
  out.residual = b - a * out.coefficients;
  return out;
}

SineFit package(const LeastSquares& ls, std::span<const double> f, bool drift, Span span,
                double rate) {
  SineFit fit;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double s = ls.coefficients(static_cast<Eigen::Index>(2 * k));
    const double c = ls.coefficients(static_cast<Eigen::Index>(2 * k + 1));
    fit.components.push_back({f[k], std::hypot(s, c), std::atan2(c, s)});
  }
  fit.offset = ls.coefficients(static_cast<Eigen::Index>(2 * f.size()));
  if (drift) fit.drift_per_s = ls.coefficients(ls.coefficients.size() - 1);
  fit.residualRms = std::sqrt(ls.residual.squaredNorm() / static_cast<double>(span.count));
  fit.samples = span.count;
  fit.start_s = static_cast<double>(span.first) / rate;
  fit.end_s = static_cast<double>(span.first + span.count) / rate;
  return fit;
}

void checkSeries(const dsp::UniformSeries& x, std::span<const double> f, const SineFitOptions& o) {
  if (!(x.rate_hz > 0.0)) throw Error("fitSine(): sample rate must be positive");
  if (!(o.settling_s >= 0.0)) throw Error("fitSine(): settling time must not be negative");
  if (f.empty()) throw Error("fitSine(): no frequency to fit");
  for (double v : f)
    if (!(v > 0.0) || !(v < 0.5 * x.rate_hz))
      throw Error("fitSine(): frequency must be within (0, rate / 2)");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x.value[i]))
      throw Error("fitSine(): sample " + std::to_string(i) + " is not finite");
}

std::size_t settledStart(const dsp::UniformSeries& x, double settling) {
  return static_cast<std::size_t>(std::ceil(settling * x.rate_hz - 1e-9));
}

// Samples before until_s (all when it is not set).
std::size_t usableEnd(const dsp::UniformSeries& x, double until) {
  if (!(until > 0.0)) return x.size();
  return std::min(x.size(), static_cast<std::size_t>(std::ceil(until * x.rate_hz - 1e-9)));
}

// THD from harmonics 2..H of f fitted to the residual of the fundamental.
double harmonicDistortion(const dsp::UniformSeries& x, Span span, double f, double a1,
                          const Eigen::VectorXd& residual, std::size_t top) {
  std::vector<double> harmonics;
  for (std::size_t h = 2; h <= top && h * f < 0.5 * x.rate_hz; ++h) harmonics.push_back(h * f);
  if (harmonics.empty() || !(a1 > 0.0)) return 0.0;
  dsp::UniformSeries r{0.0, x.rate_hz, std::vector<double>(x.size(), 0.0)};
  for (std::size_t i = 0; i < span.count; ++i)
    r.value[span.first + i] = residual(static_cast<Eigen::Index>(i));
  const auto ls = solve(r, span, harmonics, false);
  double power = 0.0;
  for (std::size_t k = 0; k < harmonics.size(); ++k)
    power += ls.coefficients.segment(static_cast<Eigen::Index>(2 * k), 2).squaredNorm();
  return std::sqrt(power) / a1;
}

}  // namespace

double wrapPhase(double phase) {
  const double w = std::remainder(phase, kTwoPi);
  return w <= -std::numbers::pi ? w + kTwoPi : w;
}

SineFit fitSine(const dsp::UniformSeries& x, double f, const SineFitOptions& o) {
  const double freq[] = {f};
  checkSeries(x, freq, o);
  const std::size_t first = settledStart(x, o.settling_s), end = usableEnd(x, o.until_s);
  const std::size_t available = end > first ? end - first : 0;
  const double cycles = std::floor(static_cast<double>(available) / x.rate_hz * f + 1e-9);
  const auto count = static_cast<std::size_t>(std::llround(cycles / f * x.rate_hz));
  if (cycles < 1.0 || count < 8 || count > available)
    throw Error("fitSine(): less than one whole cycle of " + std::to_string(1.0 / f) +
                " s remains after the settling time");
  const Span span{first, count};
  const auto ls = solve(x, span, freq, o.fitDrift);
  SineFit fit = package(ls, freq, o.fitDrift, span, x.rate_hz);
  fit.cycles = cycles;
  fit.thd =
      harmonicDistortion(x, span, f, fit.components[0].amplitude, ls.residual, o.thdHarmonics);
  return fit;
}

SineFit fitSines(const dsp::UniformSeries& x, std::span<const double> f, const SineFitOptions& o) {
  checkSeries(x, f, o);
  const std::size_t first = settledStart(x, o.settling_s), end = usableEnd(x, o.until_s);
  const std::size_t needed = 2 * f.size() + 3;
  if (end < first + std::max<std::size_t>(8, needed))
    throw Error("fitSines(): too few samples after the settling time for " +
                std::to_string(f.size()) + " frequencies");
  const Span span{first, end - first};
  SineFit fit = package(solve(x, span, f, o.fitDrift), f, o.fitDrift, span, x.rate_hz);
  double lowest = f[0];
  for (double v : f) lowest = std::min(lowest, v);
  fit.cycles = static_cast<double>(span.count) / x.rate_hz * lowest;
  return fit;
}

}  // namespace rb::program
