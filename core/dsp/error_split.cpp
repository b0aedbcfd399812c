#include "dsp/error_split.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dsp/fft.h"

namespace rb::dsp {
namespace {

bool isValid(std::span<const std::uint8_t> valid, std::size_t i) {
  return valid.empty() || valid[i] != 0;
}

void removeValidMean(std::vector<double>& v, std::span<const std::uint8_t> valid, std::size_t nv) {
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) sum += isValid(valid, i) ? v[i] : 0.0;
  const double m = sum / static_cast<double>(nv);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = isValid(valid, i) ? v[i] - m : 0.0;
}

double meanSquare(const std::vector<double>& v, std::size_t nv) {
  double s = 0.0;
  for (double a : v) s += a * a;
  return s / static_cast<double>(nv);
}

// Sums over +-half bins (a Daniell window) of a, b*conj(c)...: by running sums.
template <typename T>
std::vector<T> windowSums(const std::vector<T>& d, std::size_t half) {
  std::vector<T> cumulative(d.size() + 1, T{});
  for (std::size_t j = 0; j < d.size(); ++j) cumulative[j + 1] = cumulative[j] + d[j];
  std::vector<T> out(d.size());
  for (std::size_t j = 0; j < d.size(); ++j) {
    const std::size_t lo = j > half ? j - half : 0, hi = std::min(d.size(), j + half + 1);
    out[j] = cumulative[hi] - cumulative[lo];
  }
  return out;
}

// H_e = H - 1 at every bin of the padded grid from the smoothed cross and auto periodograms of
// e and x (+-half bins), where their coherence is significant at 5 % for the window's
// independent bins, and 0 elsewhere. Finer than any lag window and independent of M.
std::vector<Complex> errorResponse(const std::vector<Complex>& x, const std::vector<Complex>& e,
                                   std::size_t half, double independentBins) {
  const std::size_t bins = x.size();
  std::vector<double> pxx(bins), pee(bins);
  std::vector<Complex> pex(bins);
  for (std::size_t j = 0; j < bins; ++j) {
    pxx[j] = std::norm(x[j]);
    pee[j] = std::norm(e[j]);
    pex[j] = e[j] * std::conj(x[j]);
  }
  const auto sxx = windowSums(pxx, half), see = windowSums(pee, half);
  const auto sex = windowSums(pex, half);
  const double threshold = 1.0 - std::pow(0.01, 1.0 / std::max(1.0, independentBins - 1.0));
  const double floor = 1e-6 * *std::max_element(sxx.begin(), sxx.end());
  std::vector<Complex> h(bins);
  for (std::size_t j = 1; j < bins; ++j) {
    if (!(sxx[j] > floor) || !(see[j] > 0)) continue;
    if (std::norm(sex[j]) / (sxx[j] * see[j]) > threshold) h[j] = sex[j] / sxx[j];
  }
  return h;
}

// nu2 = 2 T (int G^2)^2 / int G^4 of the +-half-bin smoothed periodogram: the degrees of freedom
// of the squared spectrum, as nu = 2 T (int G)^2 / int G^2 is those of the spectrum.
double squaredSpectrumDof(const std::vector<double>& power, std::size_t half, double duration_s,
                          double binHz) {
  const auto smooth = windowSums(power, half);
  const double width = 2.0 * static_cast<double>(half) + 1.0;
  double g2 = 0.0, g4 = 0.0;
  for (std::size_t j = 1; j < smooth.size(); ++j) {
    const double g = smooth[j] / width, g2j = g * g;
    g2 += g2j;
    g4 += g2j * g2j;
  }
  return g4 > 0 ? 2.0 * duration_s * g2 * g2 * binHz / g4 : 0.0;
}

}  // namespace

ErrorSplit splitError(std::span<const double> x, std::span<const double> y, double meanX,
                      double meanY, std::span<const std::uint8_t> valid, double fs) {
  const std::size_t n = x.size();
  std::vector<double> x0(n), e(n);  // centred, 0 in the gaps
  for (std::size_t i = 0; i < n; ++i) {
    if (!isValid(valid, i)) continue;
    x0[i] = x[i] - meanX;
    e[i] = (y[i] - meanY) - x0[i];
  }
  const std::size_t nv =
      valid.empty() ? n : static_cast<std::size_t>(std::count(valid.begin(), valid.end(), 1));
  ErrorSplit out;
  out.lags = std::max<std::size_t>(1, n / 4);
  RealFft fft(fastFftLength(n + out.lags + 1));
  const std::size_t p = fft.size();
  const double binHz = fs / static_cast<double>(p);
  const double padding = static_cast<double>(p) / static_cast<double>(n);
  // +-4 of the record's own resolution bins: about 9 independent ones.
  const auto half = static_cast<std::size_t>(std::ceil(4.0 * padding));
  const double independent = (2.0 * static_cast<double>(half) + 1.0) / padding;

  // e_c = h_e * x, filtered on the padded grid.
  std::vector<Complex> xs, es;
  fft.forward(x0, xs);
  fft.forward(e, es);
  const auto response = errorResponse(xs, es, half, independent);
  std::vector<double> coherentDensity(xs.size());
  const double densityScale = 2.0 / (static_cast<double>(nv) * fs);
  for (std::size_t j = 0; j < xs.size(); ++j) {
    xs[j] *= response[j];
    coherentDensity[j] = densityScale * std::norm(xs[j]);
  }
  std::vector<double> ec;
  fft.inverse(xs, ec);
  ec.resize(n);
  for (auto& v : ec) v /= static_cast<double>(p);
  removeValidMean(ec, valid, nv);
  std::vector<double> er(n);
  for (std::size_t i = 0; i < n; ++i) er[i] = isValid(valid, i) ? e[i] - ec[i] : 0.0;
  removeValidMean(er, valid, nv);
  out.coherentVariance_deg2 = meanSquare(ec, nv);
  out.residualVariance_deg2 = meanSquare(er, nv);

  // At a coherent bin e_c also took the residual's own share there (a random error at a line of
  // the motion looks coherent in one record): the residual's periodogram is filled there from
  // its level at the neighbouring incoherent bins before its correlation is taken.
  fft.forward(er, es);
  std::vector<double> power(es.size()), open(es.size());
  for (std::size_t j = 0; j < es.size(); ++j) {
    power[j] = std::norm(es[j]);
    open[j] = response[j] == Complex{} ? 1.0 : 0.0;
  }
  std::vector<double> openPower(es.size());
  for (std::size_t j = 0; j < es.size(); ++j) openPower[j] = power[j] * open[j];
  const auto levelSum = windowSums(openPower, 2 * half), openCount = windowSums(open, 2 * half);
  std::vector<double> level(es.size());
  for (std::size_t j = 0; j < es.size(); ++j)
    level[j] = openCount[j] > 0 ? levelSum[j] / openCount[j] : power[j];
  double cross = 0.0;
  for (std::size_t j = 1; j < es.size(); ++j) {
    if (open[j] != 0.0) continue;
    const double filled = std::max(power[j], level[j]);
    // What e_c holds beyond the residual's level is the deterministic part.
    const double coherent = std::max(0.0, coherentDensity[j] - densityScale * (filled - power[j]));
    cross += coherent * densityScale * level[j] * binHz;
    power[j] = filled;
  }
  out.spectrumShapeDof = squaredSpectrumDof(power, half, static_cast<double>(nv) / fs, binHz);
  for (std::size_t j = 0; j < es.size(); ++j) es[j] = power[j];
  std::vector<double> circular;
  fft.inverse(es, circular);
  const double scale = 1.0 / (static_cast<double>(p) * static_cast<double>(nv));
  // E[R^(k)^2] = R(k)^2 + var R^(k), var R^(k) ~ (1 - k/N) S / N (Bartlett): the sum over
  // |k| <= L carries the noise floor c S, c = sum_{|k|<=L} (1 - |k|/N) / N.
  const double l = static_cast<double>(out.lags), nd = static_cast<double>(nv);
  double sum = 0.0;
  for (std::size_t k = 0; k <= out.lags; ++k) {
    const double r = circular[k] * scale;
    sum += (k == 0 ? 1.0 : 2.0) * r * r;
  }
  const double floor = (2.0 * l + 1.0) / nd - l * (l + 1.0) / (nd * nd);
  const double residual = circular[0] * scale;  // D_r with the residual's share at the lines
  out.residualVarianceOfD = 2.0 * sum / (1.0 + floor) / nd;
  // var D^ is itself estimated, and nu = 2 D^2 / var^ D runs high by Jensen's inequality,
  // E[1/v^] ~ (1 + relvar v^) / v: a record of a few dozen correlation times read nu 17 % high
  // and covered 92.7 %. The relative variance of this quadratic functional of the spectrum is
  // about 4 / nu2 (docs/method.md, "The interval"); the correction is nil for a broad spectrum.
  if (out.spectrumShapeDof > 0) out.residualVarianceOfD *= 1.0 + 4.0 / out.spectrumShapeDof;
  out.residualDof = out.residualVarianceOfD > 0
                        ? std::clamp(2.0 * residual * residual / out.residualVarianceOfD, 1.0, nd)
                        : nd;
  // (2/T) int G_c G_r df
  out.crossVarianceOfD = 2.0 / (nd / fs) * cross;
  // G_r(0) from the smoothed bins next to DC (the mean itself was removed).
  out.residualDensityAtZero = level.size() > 1 ? densityScale * level[1] : 0.0;
  return out;
}

}  // namespace rb::dsp
