#include "program/sine_fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <optional>

#include "dsp/error.h"

namespace rb::program {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Span {
  std::size_t first = 0, count = 0;
};

struct LeastSquares {
  Eigen::MatrixXd design;          // A
  Eigen::MatrixXd unitCovariance;  // (A^T A)^-1
  Eigen::VectorXd coefficients, residual;
};

double timeOf(const dsp::UniformSeries& x, std::size_t i) {
  return static_cast<double>(i) / x.rate_hz;
}

// cos and sin of 2 pi f t over the span: a phasor turned by a fixed step, rebuilt exactly every
// 256 samples so that rounding does not accumulate (and much cheaper than sin and cos each).
struct Phasor {
  Eigen::VectorXd cos, sin;
};

Phasor phasor(const dsp::UniformSeries& x, Span span, double f) {
  const auto rows = static_cast<Eigen::Index>(span.count);
  Phasor p{Eigen::VectorXd(rows), Eigen::VectorXd(rows)};
  const std::complex<double> step = std::polar(1.0, kTwoPi * f / x.rate_hz);
  std::complex<double> e;
  for (Eigen::Index r = 0; r < rows; ++r, e *= step) {
    if (r % 256 == 0)
      e = std::polar(1.0, kTwoPi * f * timeOf(x, span.first + static_cast<std::size_t>(r)));
    p.cos(r) = e.real(), p.sin(r) = e.imag();
  }
  return p;
}

// Columns: sin, cos per frequency, then the offset and (optionally) the drift about the middle.
LeastSquares solve(const dsp::UniformSeries& x, Span span, std::span<const double> f, bool drift) {
  const auto rows = static_cast<Eigen::Index>(span.count);
  const auto cols = static_cast<Eigen::Index>(2 * f.size() + (drift ? 2 : 1));
  LeastSquares out;
  Eigen::MatrixXd& a = out.design;
  a.resize(rows, cols);
  Eigen::VectorXd b(rows);
  const double tMid =
      (static_cast<double>(span.first) + 0.5 * static_cast<double>(span.count - 1)) / x.rate_hz;
  for (std::size_t k = 0; k < f.size(); ++k) {
    Phasor p = phasor(x, span, f[k]);
    a.col(static_cast<Eigen::Index>(2 * k)) = std::move(p.sin);
    a.col(static_cast<Eigen::Index>(2 * k + 1)) = std::move(p.cos);
  }
  for (Eigen::Index r = 0; r < rows; ++r) {
    const std::size_t i = span.first + static_cast<std::size_t>(r);
    a(r, static_cast<Eigen::Index>(2 * f.size())) = 1.0;
    if (drift) a(r, cols - 1) = timeOf(x, i) - tMid;
    b(r) = x.value[i];
  }
  out.coefficients = a.colPivHouseholderQr().solve(b);
  out.residual = b - a * out.coefficients;
  const Eigen::MatrixXd normal = a.transpose() * a;
  out.unitCovariance = normal.ldlt().solve(Eigen::MatrixXd::Identity(cols, cols));
  return out;
}

bool near(double a, double b, double tolerance) {
  return std::abs(a - b) < tolerance;
}

// Frequencies the residual has no free power at: the fitted ones and their harmonics 2..top.
bool occupied(double v, std::span<const double> f, std::size_t top, double halfBin) {
  for (double fk : f)
    for (std::size_t h = 1; h <= std::max<std::size_t>(1, top); ++h)
      if (near(v, static_cast<double>(h) * fk, halfBin)) return true;
  return false;
}

// The kNeighbourBins frequencies f0 +- j/T nearest to f0 that the residual is free at.
std::vector<double> neighbours(double f0, std::span<const double> f, std::size_t top, double span_s,
                               double rate) {
  std::vector<double> out;
  const double bin = 1.0 / span_s;
  for (double j = 1.0;
       out.size() < kNeighbourBins && (f0 - j * bin > 0.0 || f0 + j * bin < 0.5 * rate); ++j)
    for (double v : {f0 - j * bin, f0 + j * bin})
      if (out.size() < kNeighbourBins && v > 1.5 * bin && v < 0.5 * rate - 0.5 * bin &&
          !occupied(v, f, top, 0.5 * bin))
        out.push_back(v);
  return out;
}

// Sums over the span's samples n = 0..N-1, c = (N - 1) / 2, of e^(j psi (n - c)): the Dirichlet
// kernel D(psi) = sin(N psi / 2) / sin(psi / 2), real, and of (n - c) e^(j psi (n - c)), which is
// -j D'(psi). Near psi = 2 pi k (sin(psi / 2) ~ 0) by their limits and Taylor series.
double dirichlet(double psi, double n) {
  const double s = std::sin(0.5 * psi);
  if (std::abs(s) < 1e-12) return n * std::cos(0.5 * n * psi) / std::cos(0.5 * psi);
  return std::sin(0.5 * n * psi) / s;
}

double dirichletSlope(double psi, double n) {
  const double delta = std::remainder(psi, kTwoPi);
  if (std::abs(n * delta) < 1e-2) {  // D even about 2 pi k: D' = -N (N^2 - 1) delta / 12 there
    const double sign = std::cos(0.5 * n * (psi - delta)) / std::cos(0.5 * (psi - delta));
    return -sign * n * (n * n - 1.0) * delta / 12.0;
  }
  const double s = std::sin(0.5 * psi), c = std::cos(0.5 * psi);
  return (0.5 * n * std::cos(0.5 * n * psi) * s - 0.5 * std::sin(0.5 * n * psi) * c) / (s * s);
}

// A^T e, e = e^(-j 2 pi v t) over the span, column by column in closed form (geometric sums):
// O(columns), where the sums over the samples would be O(N columns) for each frequency.
Eigen::VectorXcd designProjection(const dsp::UniformSeries& x, Span span, std::span<const double> f,
                                  Eigen::Index cols, double v) {
  using C = std::complex<double>;
  const double n = static_cast<double>(span.count);
  const double centre = static_cast<double>(span.first) + 0.5 * (n - 1.0);  // in samples
  // sum_n e^(j psi (first + n)) for an angle psi per sample
  const auto sum = [&](double psi) { return std::polar(dirichlet(psi, n), psi * centre); };
  const double wv = kTwoPi * v / x.rate_hz;
  Eigen::VectorXcd p(cols);
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double wk = kTwoPi * f[k] / x.rate_hz;
    const C difference = sum(wk - wv), total = sum(-wk - wv);
    p(static_cast<Eigen::Index>(2 * k)) = (difference - total) / C(0.0, 2.0);  // sin
    p(static_cast<Eigen::Index>(2 * k + 1)) = 0.5 * (difference + total);      // cos
  }
  p(static_cast<Eigen::Index>(2 * f.size())) = sum(-wv);
  if (cols > static_cast<Eigen::Index>(2 * f.size() + 1))  // drift: (t - t_mid) in seconds
    p(cols - 1) = std::polar(1.0, -wv * centre) * C(0.0, -1.0) * dirichletSlope(-wv, n) / x.rate_hz;
  return p;
}

// The residual's DFT at v over the span, divided by sqrt(N (1 - h)), h = v^H (A^T A)^-1 v / N
// with v = A^T e the frequency's projection on the design: E|.|^2 is then sigma^2 for white
// noise. 0 where the fit removed most of the frequency (h >= 0.5: nothing left to see).
std::complex<double> normalisedDft(const dsp::UniformSeries& x, Span span, const LeastSquares& ls,
                                   std::span<const double> fitted, double v) {
  const Phasor e = phasor(x, span, v);  // e^(-j w t) = cos - j sin
  const Eigen::VectorXcd p = designProjection(x, span, fitted, ls.design.cols(), v);
  const Eigen::VectorXd pRe = p.real(), pIm = p.imag();
  // v^H C v for a symmetric C.
  const double vCv = pRe.dot(ls.unitCovariance * pRe) + pIm.dot(ls.unitCovariance * pIm);
  const double n = static_cast<double>(span.count), h = vCv / n;
  if (!(h < 0.5)) return 0.0;
  return std::complex<double>(ls.residual.dot(e.cos), -ls.residual.dot(e.sin)) /
         std::sqrt(n * (1.0 - h));
}

SineFit package(const dsp::UniformSeries& x, const LeastSquares& ls, std::span<const double> f,
                std::span<const double> fitted, bool drift, Span span,
                std::optional<std::size_t> top) {
  SineFit fit;
  const double span_s = static_cast<double>(span.count) / x.rate_hz;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(2 * k);
    const double s = ls.coefficients(i), c = ls.coefficients(i + 1);
    SineComponent comp;
    comp.frequency_hz = f[k];
    comp.amplitude = std::hypot(s, c);
    comp.phase_rad = std::atan2(c, s);
    comp.unitVarSin = ls.unitCovariance(i, i);
    comp.unitCovSinCos = ls.unitCovariance(i, i + 1);
    comp.unitVarCos = ls.unitCovariance(i + 1, i + 1);
    if (top)
      for (double v : neighbours(f[k], f, *top, span_s, x.rate_hz))
        comp.residualSpectrum.push_back(normalisedDft(x, span, ls, fitted, v));
    fit.components.push_back(std::move(comp));
  }
  fit.offset = ls.coefficients(static_cast<Eigen::Index>(2 * fitted.size()));
  if (drift) fit.drift_per_s = ls.coefficients(ls.coefficients.size() - 1);
  fit.samples = span.count;
  fit.start_s = static_cast<double>(span.first) / x.rate_hz;
  fit.end_s = static_cast<double>(span.first + span.count) / x.rate_hz;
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

// Harmonics 2..top of f below the Nyquist frequency.
std::vector<double> harmonicsOf(double f, std::size_t top, double rate) {
  std::vector<double> out;
  for (std::size_t h = 2; h <= top && static_cast<double>(h) * f < 0.5 * rate; ++h)
    out.push_back(static_cast<double>(h) * f);
  return out;
}

// Whether every harmonic of component k stays half a bin off the fitted frequencies and off the
// other components' harmonics.
bool separable(std::size_t k, std::span<const double> f, std::size_t top, double rate,
               double halfBin) {
  for (double v : harmonicsOf(f[k], top, rate)) {
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (near(v, f[i], halfBin)) return false;
      if (i == k) continue;
      for (double w : harmonicsOf(f[i], top, rate))
        if (near(v, w, halfBin)) return false;
    }
  }
  return true;
}

// The frequencies fitted: the fundamentals f, then, with statistics, harmonics 2..top of each
// component whose harmonics are separable (owner: the component of each harmonic). Fitting them
// with the fundamentals, not afterwards to the residual, keeps the drift column from taking a
// share of a harmonic (they are not orthogonal) and from passing it on to the fundamental.
struct Model {
  std::vector<double> frequencies;
  std::vector<std::size_t> owner;
};

// A span too short for 4 samples per column fits no harmonics (thd 0).
Model modelOf(std::span<const double> f, std::optional<std::size_t> top, double rate,
              double halfBin, std::size_t samples) {
  Model m{{f.begin(), f.end()}, {}};
  if (!top) return m;
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (!separable(k, f, *top, rate, halfBin)) continue;
    for (double v : harmonicsOf(f[k], *top, rate)) m.frequencies.push_back(v), m.owner.push_back(k);
  }
  if (4 * (2 * m.frequencies.size() + 2) > samples) return {{f.begin(), f.end()}, {}};
  return m;
}

// Each component's THD from its harmonics' coefficients, and the residual of the fundamentals
// (the harmonics count in it, as in a fit of the fundamentals alone).
void harmonicDistortion(const LeastSquares& ls, const Model& m, SineFit& fit) {
  const auto fundamentals = static_cast<Eigen::Index>(2 * fit.components.size());
  const auto harmonics = static_cast<Eigen::Index>(2 * m.owner.size());
  std::vector<double> power(fit.components.size(), 0.0);
  for (std::size_t j = 0; j < m.owner.size(); ++j)
    power[m.owner[j]] +=
        ls.coefficients.segment(fundamentals + static_cast<Eigen::Index>(2 * j), 2).squaredNorm();
  for (std::size_t k = 0; k < fit.components.size(); ++k)
    if (fit.components[k].amplitude > 0.0)
      fit.components[k].thd = std::sqrt(power[k]) / fit.components[k].amplitude;
  const Eigen::VectorXd withHarmonics =
      ls.residual + ls.design.middleCols(fundamentals, harmonics) *
                        ls.coefficients.segment(fundamentals, harmonics);
  fit.residualRms = std::sqrt(withHarmonics.squaredNorm() / static_cast<double>(fit.samples));
}

// The fit of f (with their harmonics and statistics when top is set) over the span.
SineFit fitModel(const dsp::UniformSeries& x, Span span, std::span<const double> f, bool drift,
                 std::optional<std::size_t> top) {
  const double halfBin = 0.5 * x.rate_hz / static_cast<double>(span.count);
  const Model m = modelOf(f, top, x.rate_hz, halfBin, span.count);
  const auto ls = solve(x, span, m.frequencies, drift);
  SineFit fit = package(x, ls, f, m.frequencies, drift, span, top);
  harmonicDistortion(ls, m, fit);
  return fit;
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
  SineFit fit = fitModel(x, {first, count}, freq, o.fitDrift, o.thdHarmonics);
  fit.cycles = cycles;
  fit.thd = fit.components[0].thd;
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
  const auto top = o.componentStatistics ? std::optional(o.thdHarmonics) : std::nullopt;
  SineFit fit = fitModel(x, span, f, o.fitDrift, top);
  double lowest = f[0];
  for (double v : f) lowest = std::min(lowest, v);
  fit.cycles = static_cast<double>(span.count) / x.rate_hz * lowest;
  return fit;
}

}  // namespace rb::program
