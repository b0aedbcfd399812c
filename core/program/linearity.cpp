#include "program/linearity.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dsp/error.h"

namespace rb::program {
namespace {

void checkPair(const dsp::UniformSeries& x, const dsp::UniformSeries& y) {
  if (x.size() != y.size() || x.rate_hz != y.rate_hz || x.start_s != y.start_s)
    throw Error("measureLinearity(): reference and device must be on one grid (align them first)");
}

LinearityPoint makePoint(double period, double nominal, const SineComponent& x,
                         const SineComponent& y, double residual, double thd, double tolerance) {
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
  p.thd = thd;
  p.pass = std::abs(p.gain - 1.0) <= tolerance;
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
  return makePoint(period, nominal, x.components[0], y.components[0], y.residualRms, y.thd,
                   tolerance);
}

std::vector<LinearityPoint> measureMultisineLinearity(const dsp::UniformSeries& reference,
                                                      const dsp::UniformSeries& device,
                                                      const std::vector<double>& periods,
                                                      double nominal, const SineFitOptions& o,
                                                      double tolerance) {
  checkPair(reference, device);
  const double common = commonPeriod(periods);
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
  std::vector<double> f;
  for (double t : periods) f.push_back(1.0 / t);
  SineFitOptions whole = o;
  whole.settling_s = 0.0;
  whole.until_s = 0.0;
  const SineFit x = fitSines(slice(reference, first, count), f, whole);
  const SineFit y = fitSines(slice(device, first, count), f, whole);
  std::vector<LinearityPoint> points;
  for (std::size_t k = 0; k < f.size(); ++k)
    points.push_back(makePoint(periods[k], nominal, x.components[k], y.components[k], y.residualRms,
                               0.0, tolerance));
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
  const auto n = static_cast<double>(t.points.size());
  t.gainMean = t.points.empty() ? 0.0 : sum / n;
  double ss = 0.0;
  for (const auto& p : t.points) ss += (p.gain - t.gainMean) * (p.gain - t.gainMean);
  t.gainStd = t.points.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
  return t;
}

}  // namespace rb::program
