#include "program/linearity.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "dsp/error.h"

namespace rb::program {
namespace {

void checkPair(const dsp::UniformSeries& x, const dsp::UniformSeries& y) {
  if (x.size() != y.size() || x.rate_hz != y.rate_hz || x.start_s != y.start_s)
    throw Error("measureLinearity(): reference and device must be on one grid (align them first)");
}

struct GainPhaseUncertainty {
  double gain = 0.0, phase_rad = 0.0, dof = 0.0;
};

// The residuals' spectral levels at the frequency, per sample: reference, device and their
// cross-spectrum, averaged over the neighbouring frequencies both fits kept (sine_fit.h).
struct ResidualLevels {
  double xx = 0.0, yy = 0.0;
  std::complex<double> xy;
  std::size_t count = 0;
};

ResidualLevels residualLevels(const SineComponent& x, const SineComponent& y) {
  ResidualLevels l;
  l.count = std::min(x.residualSpectrum.size(), y.residualSpectrum.size());
  for (std::size_t i = 0; i < l.count; ++i) {
    const auto rx = x.residualSpectrum[i], ry = y.residualSpectrum[i];
    l.xx += std::norm(rx), l.yy += std::norm(ry), l.xy += rx * std::conj(ry);
  }
  if (l.count == 0) return l;
  const auto n = static_cast<double>(l.count);
  l.xx /= n, l.yy /= n, l.xy /= n;
  return l;
}

// Covariance of (a_x, b_x, a_y, b_y): each fit's (A^T A)^-1 block times its residual level; the
// cross block from the cross-spectrum s (a residual common to both records, e.g. motion the
// encoder and the sensor both see, is not an error of K): for a sine coefficient pair
// a = -2 Im D / N, b = 2 Re D / N of the residual's DFT D, cov = (2/N) [[Re s, -Im s], [Im s,
// Re s]], 2/N being the mean diagonal of the block.
Eigen::Matrix4d coefficientCovariance(const SineComponent& x, const ResidualLevels& l) {
  Eigen::Matrix2d unit;
  unit << x.unitVarSin, x.unitCovSinCos, x.unitCovSinCos, x.unitVarCos;
  Eigen::Matrix2d quadrature;
  quadrature << 0.0, -1.0, 1.0, 0.0;
  const Eigen::Matrix2d cross = l.xy.real() * unit + l.xy.imag() * 0.5 * unit.trace() * quadrature;
  Eigen::Matrix4d c;
  c << l.xx * unit, cross, cross.transpose(), l.yy * unit;
  return c;
}

// The law of propagation (JCGM 100:2008, eq. 13) for K = |Y| / |X| and phi = arg Y - arg X with
// (a, b) = A (cos phi, sin phi) of each fit.
GainPhaseUncertainty propagate(const SineComponent& x, const SineComponent& y) {
  const ResidualLevels l = residualLevels(x, y);
  if (l.count == 0 || !(y.amplitude > 0.0)) return {};
  const double ax = x.amplitude * std::cos(x.phase_rad), bx = x.amplitude * std::sin(x.phase_rad);
  const double ay = y.amplitude * std::cos(y.phase_rad), by = y.amplitude * std::sin(y.phase_rad);
  const double x2 = x.amplitude * x.amplitude, y2 = y.amplitude * y.amplitude;
  const double k = y.amplitude / x.amplitude;
  const Eigen::Vector4d cGain = k * Eigen::Vector4d(-ax / x2, -bx / x2, ay / y2, by / y2);
  const Eigen::Vector4d cPhase(bx / x2, -ax / x2, -by / y2, ay / y2);
  const Eigen::Matrix4d cov = coefficientCovariance(x, l);
  return {std::sqrt(std::max(0.0, cGain.dot(cov * cGain))),
          std::sqrt(std::max(0.0, cPhase.dot(cov * cPhase))), 2.0 * static_cast<double>(l.count)};
}

dsp::Decision decidePoint(const LinearityPoint& p, double tolerance) {
  return dsp::decide(std::abs(p.gain - 1.0), kLinearityCoverageFactor * p.uGain, tolerance,
                     dsp::DecisionRule::Guarded);
}

LinearityPoint makePoint(double period, double nominal, const SineComponent& x,
                         const SineComponent& y, double residual, double tolerance) {
  if (!(x.amplitude > 0.0))
    throw Error("measureLinearity(): the reference shows no motion at the " +
                std::to_string(period) + " s period");
  LinearityPoint p;
  p.period_s = period;
  p.amplitude_deg = nominal;
  p.amplitudeReference_deg = x.amplitude;
  p.amplitudeDevice_deg = y.amplitude;
  p.gain = y.amplitude / x.amplitude;
  p.phase_deg = wrapPhase(y.phase_rad - x.phase_rad) * 180.0 / std::numbers::pi;
  p.residual_deg = residual;
  p.thd = y.thd;
  p.pass = std::abs(p.gain - 1.0) <= tolerance;
  const GainPhaseUncertainty u = propagate(x, y);
  p.uGain = u.gain;
  p.uPhase_deg = u.phase_rad * 180.0 / std::numbers::pi;
  p.uDof = u.dof;
  p.decision = decidePoint(p, tolerance);
  return p;
}

// The samples from `first`, `count` long, as a series of their own (phases then refer to it).
dsp::UniformSeries slice(const dsp::UniformSeries& s, std::size_t first, std::size_t count) {
  dsp::UniformSeries out{s.start_s + static_cast<double>(first) / s.rate_hz, s.rate_hz, {}};
  out.value.assign(s.value.begin() + static_cast<std::ptrdiff_t>(first),
                   s.value.begin() + static_cast<std::ptrdiff_t>(first + count));
  return out;
}

}  // namespace

LinearityPoint measureLinearity(const dsp::UniformSeries& reference,
                                const dsp::UniformSeries& device, double period, double nominal,
                                const SineFitOptions& o, double tolerance) {
  checkPair(reference, device);
  if (!(period > 0.0)) throw Error("measureLinearity(): period must be positive");
  const SineFit x = fitSine(reference, 1.0 / period, o);
  const SineFit y = fitSine(device, 1.0 / period, o);
  return makePoint(period, nominal, x.components[0], y.components[0], y.residualRms, tolerance);
}

std::vector<LinearityPoint> measureMultisineLinearity(const dsp::UniformSeries& reference,
                                                      const dsp::UniformSeries& device,
                                                      const std::vector<double>& periods,
                                                      const std::vector<double>& toneAmplitudes,
                                                      const SineFitOptions& o, double tolerance,
                                                      double commonPeriod_s) {
  checkPair(reference, device);
  if (!toneAmplitudes.empty() && toneAmplitudes.size() != periods.size())
    throw Error("measureMultisineLinearity(): one nominal amplitude per period, or none");
  const MultisineTones tones = linearityMultisineTones(periods, commonPeriod_s);
  const double common = tones.commonPeriod_s;
  const auto first = static_cast<std::size_t>(std::ceil(o.settling_s * reference.rate_hz - 1e-9));
  const double end = o.until_s > 0.0 ? std::min(o.until_s * reference.rate_hz,
                                                static_cast<double>(reference.size()))
                                     : static_cast<double>(reference.size());
  const double available = std::max(0.0, end - static_cast<double>(first)) / reference.rate_hz;
  const double repeats = std::floor(available / common + 1e-9);
  if (repeats < 1.0)
    throw Error(
        "measureMultisineLinearity(): the run after settling is shorter than the common period " +
        std::to_string(common) + " s");
  const auto count = static_cast<std::size_t>(std::llround(repeats * common * reference.rate_hz));
  const std::vector<double>& f = tones.frequencies_hz;
  SineFitOptions whole = o;
  whole.settling_s = 0.0;
  whole.until_s = 0.0;
  whole.thdHarmonics = std::min<std::size_t>(o.thdHarmonics, 3);  // the separated harmonics
  whole.componentStatistics = true;
  const SineFit x = fitSines(slice(reference, first, count), f, whole);
  const SineFit y = fitSines(slice(device, first, count), f, whole);
  std::vector<LinearityPoint> points;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double nominal = toneAmplitudes.empty() ? x.components[k].amplitude : toneAmplitudes[k];
    points.push_back(
        makePoint(1.0 / f[k], nominal, x.components[k], y.components[k], y.residualRms, tolerance));
  }
  return points;
}

TimeSpan steadySpan(const StandProgram& p, double runStart_s, double period_s, double settle_s) {
  if (!(period_s > 0.0) || !(settle_s >= 0.0))
    throw Error("steadySpan(): need period > 0 and settling >= 0");
  const double from = runStart_s + p.ramp_s + settle_s;
  const double steady = p.duration_s - 2.0 * p.ramp_s - settle_s;
  const double periods = std::floor(steady / period_s + 1e-9);
  if (periods < 1.0)
    throw Error("steadySpan(): the run's steady part after settling is shorter than one period (" +
                std::to_string(period_s) + " s)");
  return {from, from + periods * period_s};
}

void decideLinearity(LinearityTable& t) {
  bool allPass = !t.points.empty(), anyFail = t.points.empty();
  for (auto& p : t.points) {
    p.decision = decidePoint(p, t.tolerance);
    allPass = allPass && p.decision == dsp::Decision::Pass;
    anyFail = anyFail || p.decision == dsp::Decision::Fail;
  }
  t.decision = anyFail   ? dsp::Decision::Fail
               : allPass ? dsp::Decision::Pass
                         : dsp::Decision::NoStatement;
}

LinearityTable makeLinearityTable(std::vector<LinearityPoint> points, double tolerance) {
  if (!(tolerance > 0.0)) throw Error("makeLinearityTable(): tolerance must be positive");
  LinearityTable t;
  t.tolerance = tolerance;
  t.points = std::move(points);
  t.pass = !t.points.empty();
  double sum = 0.0;
  for (auto& p : t.points) {
    p.pass = std::abs(p.gain - 1.0) <= tolerance;
    t.pass = t.pass && p.pass;
    sum += p.gain;
  }
  decideLinearity(t);
  const auto n = static_cast<double>(t.points.size());
  t.gainMean = t.points.empty() ? 0.0 : sum / n;
  double ss = 0.0;
  for (const auto& p : t.points) ss += (p.gain - t.gainMean) * (p.gain - t.gainMean);
  t.gainStd = t.points.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
  return t;
}

}  // namespace rb::program
