#include "dsp/error_split.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include "dsp/error.h"
#include "dsp/fft.h"

namespace rb::dsp {
namespace {

bool isValid(std::span<const std::uint8_t> valid, std::size_t i) {
  return valid.empty() || valid[i] != 0;
}

// Sums of d[j] = term(j) over the window [j - half, j + half] (clipped to [0, bins)), for
// j = 0, 1, 2, ... in turn: a Daniell window by running sums c[hi] - c[lo] of the prefix sums
// c[k] = d[0] + ... + d[k-1], of which only the window's span is kept (no bin-sized arrays).
// The ring's size is a power of two, so that its index is a mask, not a division (three per bin
// and sum were a third of the split's time).
template <typename T, typename Term>
class WindowSums {
 public:
  WindowSums(std::size_t bins, std::size_t half, Term term)
      : bins_(bins),
        half_(half),
        term_(term),
        ring_(std::bit_ceil(2 * half + 2), T{}),
        mask_(ring_.size() - 1) {}
  T next() {
    const std::size_t j = j_++;
    const std::size_t lo = j > half_ ? j - half_ : 0, hi = std::min(bins_, j + half_ + 1);
    while (done_ < hi) {
      prefix_ = prefix_ + term_(done_);
      ++done_;
      ring_[done_ & mask_] = prefix_;
    }
    return ring_[hi & mask_] - ring_[lo & mask_];
  }

 private:
  std::size_t bins_, half_;
  Term term_;
  std::vector<T> ring_;  // c[k] at k & mask_, for k within the current window
  std::size_t mask_;
  T prefix_{};
  std::size_t j_ = 0, done_ = 0;
};

template <typename T, typename Term>
WindowSums<T, Term> windowSumsOf(std::size_t bins, std::size_t half, Term term) {
  return WindowSums<T, Term>(bins, half, term);
}

// H_e = H - 1 at every bin of the padded grid from the smoothed cross and auto periodograms of
// e and x (+-half bins), where their coherence is significant at 5 % for the window's
// independent bins, and 0 elsewhere. Finer than any lag window and independent of M.
// Writes H_e X (the coherent error's spectrum) into `product` and returns open[j] = 1 where
// H_e = 0.
std::vector<std::uint8_t> errorResponse(std::span<const Complex> x, std::span<const Complex> e,
                                        std::size_t half, double independentBins,
                                        std::span<Complex> product) {
  const std::size_t bins = x.size();
  std::vector<std::uint8_t> open(bins, 1);
  const auto normX = [&](std::size_t j) { return std::norm(x[j]); };
  double maxSxx = 0.0;
  {
    auto sxx = windowSumsOf<double>(bins, half, normX);
    for (std::size_t j = 0; j < bins; ++j) maxSxx = std::max(maxSxx, sxx.next());
  }
  auto sxx = windowSumsOf<double>(bins, half, normX);
  auto see = windowSumsOf<double>(bins, half, [&](std::size_t j) { return std::norm(e[j]); });
  auto sex =
      windowSumsOf<Complex>(bins, half, [&](std::size_t j) { return e[j] * std::conj(x[j]); });
  const double threshold = 1.0 - std::pow(0.01, 1.0 / std::max(1.0, independentBins - 1.0));
  const double floor = 1e-6 * maxSxx;
  for (std::size_t j = 0; j < bins; ++j) {
    const double sxxj = sxx.next(), seej = see.next();
    const Complex sexj = sex.next();
    product[j] = Complex{};
    if (j == 0 || !(sxxj > floor) || !(seej > 0)) continue;
    if (std::norm(sexj) / (sxxj * seej) > threshold) {
      const Complex h = sexj / sxxj;
      product[j] = x[j] * h;
      open[j] = h == Complex{} ? 1 : 0;
    }
  }
  return open;
}

// nu2 = 2 T (int G^2)^2 / int G^4 of the +-half-bin smoothed periodogram: the degrees of freedom
// of the squared spectrum, as nu = 2 T (int G)^2 / int G^2 is those of the spectrum.
// power: the periodogram in the real parts.
double squaredSpectrumDof(std::span<const Complex> power, std::size_t half, double duration_s,
                          double binHz) {
  auto smooth =
      windowSumsOf<double>(power.size(), half, [&](std::size_t j) { return power[j].real(); });
  const double width = 2.0 * static_cast<double>(half) + 1.0;
  double g2 = 0.0, g4 = 0.0;
  if (!power.empty()) smooth.next();  // bin 0 (DC) is left out
  for (std::size_t j = 1; j < power.size(); ++j) {
    const double g = smooth.next() / width, g2j = g * g;
    g2 += g2j;
    g4 += g2j * g2j;
  }
  return g4 > 0 ? 2.0 * duration_s * g2 * g2 * binHz / g4 : 0.0;
}

}  // namespace

std::size_t splitLags(std::size_t n) {
  return std::max<std::size_t>(1, n / 4);
}

std::size_t splitFftLength(std::size_t n) {
  return fastFftLength(n + splitLags(n) + 1);
}

ErrorSplit splitError(std::span<const double> x, std::span<const double> y, double meanX,
                      double meanY, std::span<const std::uint8_t> valid, double fs) {
  RealFft fft(splitFftLength(x.size()));
  SpectrumBuffer xs, es;
  fft.forward(x, xs, meanX, valid);
  const auto real = fft.realBuffer();
  for (std::size_t i = 0; i < x.size(); ++i)  // e = (y - meanY) - x0 beside x0 = x - meanX
    real[i] = isValid(valid, i) ? (y[i] - meanY) - real[i] : 0.0;
  fft.forwardOfRealBuffer(es);
  return splitErrorFromSpectra(fft, xs.span(), es, x, y, meanX, meanY, valid, fs);
}

ErrorSplit splitErrorFromSpectra(RealFft& fft, std::span<Complex> xs, SpectrumBuffer& es,
                                 std::span<const double> x, std::span<const double> y, double meanX,
                                 double meanY, std::span<const std::uint8_t> valid, double fs) {
  const std::size_t n = x.size();
  if (fft.size() != splitFftLength(n) || xs.size() != fft.spectrumSize() ||
      es.size() != fft.spectrumSize())
    throw Error("splitErrorFromSpectra(): spectra of the wrong length");
  const std::size_t nv =
      valid.empty() ? n : static_cast<std::size_t>(std::count(valid.begin(), valid.end(), 1));
  ErrorSplit out;
  out.lags = splitLags(n);
  const std::size_t p = fft.size();
  const double binHz = fs / static_cast<double>(p);
  const double padding = static_cast<double>(p) / static_cast<double>(n);
  // +-4 of the record's own resolution bins: about 9 independent ones.
  const auto half = static_cast<std::size_t>(std::ceil(4.0 * padding));
  const double independent = (2.0 * static_cast<double>(half) + 1.0) / padding;

  // e_c = h_e * x, filtered on the padded grid, in the transform's own buffers.
  const auto product = fft.spectrumBuffer();
  const auto open = errorResponse(xs, es.span(), half, independent, product);
  const std::size_t bins = product.size();
  // X is done with: its bins keep G_c (real parts) and, below, the residual's level (imaginary).
  const double densityScale = 2.0 / (static_cast<double>(nv) * fs);
  for (std::size_t j = 0; j < bins; ++j) xs[j] = densityScale * std::norm(product[j]);
  fft.executeInverse();
  // ec = real[0..n) / p, its valid mean removed, and er = e - ec beside it; both 0 in the gaps.
  const auto real = fft.realBuffer();
  double ecSum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    real[i] /= static_cast<double>(p);
    ecSum += isValid(valid, i) ? real[i] : 0.0;
  }
  const double ecMean = ecSum / static_cast<double>(nv);
  double ecSquares = 0.0, erSum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!isValid(valid, i)) {
      real[i] = 0.0;
      continue;
    }
    const double ec = real[i] - ecMean;
    ecSquares += ec * ec;
    const double x0 = x[i] - meanX;
    const double er = ((y[i] - meanY) - x0) - ec;
    real[i] = er;
    erSum += er;
  }
  const double erMean = erSum / static_cast<double>(nv);
  double erSquares = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (isValid(valid, i)) real[i] -= erMean;
    erSquares += real[i] * real[i];
  }
  std::fill(real.begin() + static_cast<std::ptrdiff_t>(n), real.end(), 0.0);
  out.coherentVariance_deg2 = ecSquares / static_cast<double>(nv);
  out.residualVariance_deg2 = erSquares / static_cast<double>(nv);

  // At a coherent bin e_c also took the residual's own share there (a random error at a line of
  // the motion looks coherent in one record): the residual's periodogram is filled there from
  // its level at the neighbouring incoherent bins before its correlation is taken.
  fft.forwardOfRealBuffer(es);
  // The residual's periodogram in the real parts of its own spectrum's bins.
  const auto power = es.span();
  for (std::size_t j = 0; j < bins; ++j) power[j] = std::norm(power[j]);
  {
    auto levelSum = windowSumsOf<double>(
        bins, 2 * half, [&](std::size_t j) { return power[j].real() * (open[j] ? 1.0 : 0.0); });
    auto openCount =
        windowSumsOf<double>(bins, 2 * half, [&](std::size_t j) { return open[j] ? 1.0 : 0.0; });
    for (std::size_t j = 0; j < bins; ++j) {
      const double count = openCount.next(), sum = levelSum.next();
      xs[j].imag(count > 0 ? sum / count : power[j].real());
    }
  }
  double cross = 0.0;
  for (std::size_t j = 1; j < bins; ++j) {
    if (open[j]) continue;
    const double p0 = power[j].real(), level = xs[j].imag();
    const double filled = std::max(p0, level);
    // What e_c holds beyond the residual's level is the deterministic part.
    const double coherent = std::max(0.0, xs[j].real() - densityScale * (filled - p0));
    cross += coherent * densityScale * level * binHz;
    power[j] = filled;
  }
  out.residualDensityAtZero = bins > 1 ? densityScale * xs[1].imag() : 0.0;
  out.spectrumShapeDof = squaredSpectrumDof(power, half, static_cast<double>(nv) / fs, binHz);
  std::copy(power.begin(), power.end(), product.begin());
  fft.executeInverse();
  const auto circular = fft.realBuffer();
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
  return out;
}

}  // namespace rb::dsp
