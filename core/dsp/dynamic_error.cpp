#include "dsp/dynamic_error.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
#include <sstream>

#include "dsp/diagnostics.h"
#include "dsp/error.h"
#include "dsp/error_split.h"
#include "dsp/fft.h"
#include "dsp/statistics.h"
#include "dsp/transfer.h"
#include "dsp/uncertainty.h"
#include "dsp/welch.h"

namespace rb::dsp {
namespace {

constexpr std::size_t kMinimumSamples = 32;

void checkInputs(std::span<const double> x, std::span<const double> y, double fs) {
  if (x.size() != y.size())
    throw Error("analyzeDynamicError(): reference and device differ in length");
  if (x.size() < kMinimumSamples) {
    std::ostringstream msg;
    msg << "analyzeDynamicError(): " << x.size() << " samples; at least " << kMinimumSamples
        << " are needed";
    throw Error(msg.str());
  }
  if (!(fs > 0) || !std::isfinite(fs))
    throw Error("analyzeDynamicError(): sample rate must be positive");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      std::ostringstream msg;
      msg << "analyzeDynamicError(): non-finite value at sample " << i;
      throw Error(msg.str());
    }
  }
}

bool isValid(std::span<const std::uint8_t> valid, std::size_t i) {
  return valid.empty() || valid[i] != 0;
}

double validMean(std::span<const double> v, std::span<const std::uint8_t> valid) {
  if (valid.empty()) return mean(v);
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (valid[i]) sum += v[i], ++n;
  return n ? sum / static_cast<double>(n) : 0.0;
}

// y_calibrated = (y - offset) / scale, after checking the calibration.
std::vector<double> calibrated(std::span<const double> y, const StaticCalibration& c) {
  if (!(c.scale != 0) || !std::isfinite(c.scale))
    throw Error("analyzeDynamicError(): calibration scale must be finite and non-zero");
  if (!std::isfinite(c.offset_deg))
    throw Error("analyzeDynamicError(): calibration offset must be finite");
  std::vector<double> out(y.begin(), y.end());
  for (double& v : out) v = (v - c.offset_deg) / c.scale;
  return out;
}

// Sum over valid samples of e^2, e = (y - meanY) - (x - meanX), without storing e.
double centredErrorSquares(std::span<const double> x, std::span<const double> y, double meanX,
                           double meanY, std::span<const std::uint8_t> valid) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = (y[i] - meanY) - (x[i] - meanX);
    if (isValid(valid, i)) sum += e * e;
  }
  return sum;
}

// The lags 0..M of an unnormalised circular correlation (or its negative lags), scaled.
std::vector<double> lagsOf(std::span<const double> circular, std::size_t maxLag, double scale,
                           bool negative = false) {
  std::vector<double> r(maxLag + 1);
  r[0] = circular[0] * scale;
  for (std::size_t k = 1; k <= maxLag; ++k)
    r[k] = circular[negative ? circular.size() - k : k] * scale;
  return r;
}

struct Correlations {
  std::vector<double> re, rxy, ryx;  // R_e, R_xy, R_yx at lags 0..M
  double rx0 = 0.0, ry0 = 0.0;       // R_x(0), R_y(0)
  ErrorSplit split;
};

// With gaps, lag k has P(k) valid pairs instead of N - k: rescaling each lag's sum by
// (N - k) / P(k) gives the biased estimate the gap-free record would have had (Bendat & Piersol,
// Random Data, 4th ed., sec. 11.4.2, correlations of records with missing data).
void correctForGaps(Correlations& c, RealFft& fft, std::span<const std::uint8_t> valid,
                    double scale) {
  const auto real = fft.realBuffer();
  std::copy(valid.begin(), valid.end(), real.begin());
  std::fill(real.begin() + static_cast<std::ptrdiff_t>(valid.size()), real.end(), 0.0);
  SpectrumBuffer mask;
  fft.forwardOfRealBuffer(mask);
  const auto product = fft.spectrumBuffer();
  for (std::size_t j = 0; j < product.size(); ++j) product[j] = std::norm(mask.span()[j]);
  fft.executeInverse();
  const auto pairs = lagsOf(fft.realBuffer(), c.re.size() - 1, scale);  // P(k) / N
  const double n = static_cast<double>(valid.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const double f = pairs[k] > 0.5 / n ? (1.0 - static_cast<double>(k) / n) / pairs[k] : 0.0;
    c.re[k] *= f;
    c.rxy[k] *= f;
    c.ryx[k] *= f;
  }
}

// The centred records' spectra X and Y, taken once on one padded length, serve the correlations
// and the split of e (error_split.h): R_xy and R_yx from one inverse of conj(X) Y, R_e from one
// of |Y - X|^2 (eq. (2) without its cancellation: R_y + R_x - R_xy - R_yx is the correlation of
// e = y - x), then the split from X and E = Y - X. Four transforms of N + N/4 instead of five of
// N + M and two more of N + N/4. When M exceeds the split's N/4 lags (an override), the
// correlations get their own longer transform.
Correlations correlateAndSplit(std::span<const double> x, std::span<const double> y, double meanX,
                               double meanY, std::span<const std::uint8_t> valid, double fs,
                               std::size_t maxLag) {
  const std::size_t n = x.size();
  const bool shared = maxLag <= splitLags(n);
  RealFft fft(shared ? splitFftLength(n) : fastFftLength(n + maxLag + 1));
  SpectrumBuffer xs, es;
  fft.forward(x, xs, meanX, valid);
  fft.forward(y, es, meanY, valid);  // Y for now, E below
  const double scale = 1.0 / (static_cast<double>(fft.size()) * static_cast<double>(n));
  Correlations c;
  auto product = fft.spectrumBuffer();
  const auto X = xs.span();
  const auto E = es.span();
  for (std::size_t j = 0; j < product.size(); ++j) {
    const double ar = X[j].real(), ai = X[j].imag(), br = E[j].real(), bi = E[j].imag();
    product[j] = Complex(ar * br + ai * bi, ar * bi - ai * br);  // conj(X) Y
    E[j] -= X[j];
  }
  fft.executeInverse();
  // conj(X) Y is the transform of sum_n x(n) y(n+k); its negative lags give R_yx.
  c.rxy = lagsOf(fft.realBuffer(), maxLag, scale);
  c.ryx = lagsOf(fft.realBuffer(), maxLag, scale, true);
  for (std::size_t j = 0; j < product.size(); ++j) product[j] = std::norm(E[j]);
  fft.executeInverse();
  c.re = lagsOf(fft.realBuffer(), maxLag, scale);
  if (!valid.empty()) correctForGaps(c, fft, valid, scale);
  double sxx = 0.0, syy = 0.0, count = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!isValid(valid, i)) continue;
    sxx += (x[i] - meanX) * (x[i] - meanX);
    syy += (y[i] - meanY) * (y[i] - meanY);
    count += 1.0;
  }
  c.rx0 = sxx / count;
  c.ry0 = syy / count;
  c.split = shared ? splitErrorFromSpectra(fft, X, es, x, y, meanX, meanY, valid, fs)
                   : splitError(x, y, meanX, meanY, valid, fs);
  return c;
}

std::size_t countValid(std::span<const std::uint8_t> valid, std::size_t n) {
  if (valid.empty()) return n;
  if (valid.size() != n) throw Error("analyzeDynamicError(): the validity mask differs in length");
  return static_cast<std::size_t>(std::count(valid.begin(), valid.end(), std::uint8_t{1}));
}

std::size_t resolveMaxLag(std::size_t n, double fs, const AnalysisOptions& o) {
  if (!o.maxLag_s) return chooseMaxLag(n, fs, o.lowestFrequency_hz);
  if (!(*o.maxLag_s > 0) || !std::isfinite(*o.maxLag_s))
    throw Error("analyzeDynamicError(): maximum lag must be positive and finite");
  // Clipped as a double: an override longer than the record overflows every integer type.
  const double m = std::clamp(std::round(*o.maxLag_s * fs), 1.0, static_cast<double>(n - 1));
  return static_cast<std::size_t>(m);
}

// Eq. (2) cancels correlations of size R_x(0) + R_y(0), and centring leaves rounding of the
// means' size: a remainder below a few hundred ulps of these is rounding, not error (a pure-bias
// device), and taken as zero so that it gives no NaN interval and no spurious shares or flags.
double roundingLevel(const Correlations& c, double meanX, double meanY) {
  constexpr double ulps = 256.0 * std::numeric_limits<double>::epsilon();
  const double centring = ulps * (std::fabs(meanX) + std::fabs(meanY));
  return ulps * (c.rx0 + c.ry0) + centring * centring;
}

double shareOf(double area, double total) {
  return std::clamp(area / total, 0.0, 1.0);
}

void setConfidenceInterval(AnalysisResult& r, const ErrorSplit& split, double confidence) {
  r.coherentVariance_deg2 = split.coherentVariance_deg2;
  r.residualVariance_deg2 = split.residualVariance_deg2;
  r.residualDof = split.residualDof;
  r.varianceOfVariance_deg4 = split.residualVarianceOfD + split.crossVarianceOfD;
  r.biasUncertainty_deg = std::sqrt(split.residualDensityAtZero / (2.0 * r.duration_s));
  const double d = r.errorVariance_deg2;
  const double n = static_cast<double>(r.samples);
  r.degreesOfFreedom = r.varianceOfVariance_deg4 > 0
                           ? std::clamp(2.0 * d * d / r.varianceOfVariance_deg4, 1.0, 1e12)
                           : n;
  const double alpha = 1.0 - confidence;
  const double nu = r.degreesOfFreedom;
  r.ciLow_deg = std::sqrt(nu * d / chiSquareQuantile(nu, 1.0 - alpha / 2.0));
  r.ciHigh_deg = std::sqrt(nu * d / chiSquareQuantile(nu, alpha / 2.0));
}

void setBand(AnalysisResult& r, const AnalysisOptions& o) {
  if (!o.workingBand) return;
  const Band b = *o.workingBand;
  if (!(b.high_hz > b.low_hz) || b.low_hz < 0)
    throw Error("analyzeDynamicError(): working band needs 0 <= low < high");
  if (!(b.low_hz < r.sampleRate_hz / 2.0))
    throw Error("analyzeDynamicError(): working band starts at or above fs/2");
  r.band = b;
  // The Tukey-Hanning spectral window has negative side lobes: a band's area may dip below
  // zero next to a strong line, but a variance cannot.
  r.bandVariance_deg2 = std::max(0.0, bandArea(r.psd, b));
  r.bandRms_deg = std::sqrt(r.bandVariance_deg2);
  if (r.errorVariance_deg2 > 0) {
    r.shareBelowBand = shareOf(bandArea(r.psd, {0.0, b.low_hz}), r.errorVariance_deg2);
    const double above = bandArea(r.psd, {b.high_hz, r.sampleRate_hz / 2.0});
    r.shareAboveBand = shareOf(above, r.errorVariance_deg2);
  }
}

// Welch segments of 4 M (capped at N/4, so that at least 7 overlapped segments average) resolve
// the lines of a multisine four times finer than the lag window, which keeps the windowed
// cross terms of neighbouring tones out of the variance and the transfer estimate.
std::size_t welchSegmentFor(std::size_t n, std::size_t maxLag) {
  return std::min(n, std::max<std::size_t>(std::min(4 * maxLag, n / 4), 64));
}

// e = y - x and Welch's estimate is linear in the record, so G_ee = G_xx + G_yy - 2 Re G_xy:
// the error PSD without a third pass of segment FFTs.
Spectrum errorWelchPsd(const CrossSpectra& s) {
  Spectrum psd;
  psd.frequency_hz = s.frequency_hz;
  psd.density.resize(s.gxx.size());
  for (std::size_t j = 0; j < s.gxx.size(); ++j)
    psd.density[j] = std::max(0.0, s.gxx[j] + s.gyy[j] - 2.0 * s.gxy[j].real());
  return psd;
}

double summedArea(const Spectrum& s) {
  double sum = 0.0;
  for (double d : s.density) sum += d;  // Welch densities already halve DC and Nyquist
  return sum * s.step_hz();
}

// Halving the segment until one fits between the gaps: a cross-check at coarser resolution
// rather than none.
CrossSpectra gapFreeSpectra(std::span<const double> x, std::span<const double> y, double fs,
                            std::size_t segment, std::span<const std::uint8_t> valid) {
  for (;;) {
    try {
      return welchCrossSpectra(x, y, fs, segment, valid);
    } catch (const Error&) {
      if (segment < 128)
        throw Error("analyzeDynamicError(): no stretch of 64 samples between the gaps");
      segment /= 2;
    }
  }
}

void setSpectralCrossChecks(AnalysisResult& r, const CrossSpectra& spectra, const Correlations& c) {
  r.referencePsd.frequency_hz = spectra.frequency_hz;
  r.referencePsd.density = spectra.gxx;
  r.welchPsd = errorWelchPsd(spectra);
  r.welchRms_deg = std::sqrt(summedArea(r.welchPsd));
  r.transfer = transferFromSpectra(spectra);
  const MotionSplit split = motionCorrelatedVariance(spectra);
  r.motionVariance_deg2 = std::min(split.motionVariance, r.errorVariance_deg2);
  r.noiseVariance_deg2 = r.errorVariance_deg2 - r.motionVariance_deg2;
  r.motionShare = r.errorVariance_deg2 > 0 ? r.motionVariance_deg2 / r.errorVariance_deg2 : 0.0;
  r.latency_s = apparentLatency(c.rxy, c.ryx, spectra, r.sampleRate_hz);
}

}  // namespace

std::size_t chooseMaxLag(std::size_t samples, double sampleRateHz, double lowestFrequencyHz) {
  if (samples < 2) throw Error("chooseMaxLag(): needs at least 2 samples");
  if (!(lowestFrequencyHz > 0) || !std::isfinite(lowestFrequencyHz))  // NaN would reach a cast
    throw Error("chooseMaxLag(): lowest frequency of interest must be positive and finite");
  const double byResolution = std::ceil(2.0 * sampleRateHz / std::max(lowestFrequencyHz, 1e-6));
  const std::size_t byStability = samples / 10;
  auto m = static_cast<std::size_t>(std::min(byResolution, static_cast<double>(byStability)));
  m = std::max(m, std::min<std::size_t>(16, samples - 1));
  return std::min(m, samples - 1);
}

namespace {

// records: null, or what aligned records know (RecordInputs); without it, the budget takes the
// grid's own resolutions.
AnalysisResult analyze(std::span<const double> x, std::span<const double> yRaw, double fs,
                       const AnalysisOptions& o, std::span<const std::uint8_t> valid,
                       const RecordInputs* records) {
  checkInputs(x, yRaw, fs);
  const std::size_t nValid = countValid(valid, x.size());
  if (nValid < kMinimumSamples) {
    std::ostringstream msg;
    msg << "analyzeDynamicError(): " << nValid << " valid samples between the gaps; at least "
        << kMinimumSamples << " are needed";
    throw Error(msg.str());
  }
  if (nValid == x.size()) valid = {};
  if (!(o.confidence > 0 && o.confidence < 1))
    throw Error("analyzeDynamicError(): confidence must be in (0, 1)");
  // No copy of the device record unless a calibration changes it.
  const std::vector<double> yCalibrated =
      o.calibration ? calibrated(yRaw, *o.calibration) : std::vector<double>{};
  const std::span<const double> y = o.calibration ? std::span<const double>(yCalibrated) : yRaw;

  AnalysisResult r;
  r.samples = nValid;
  r.gridSamples = x.size();
  r.sampleRate_hz = fs;
  r.duration_s = static_cast<double>(nValid) / fs;
  r.window = o.window;

  const double meanX = validMean(x, valid), meanY = validMean(y, valid);
  r.bias_deg = meanY - meanX;

  r.maxLag = resolveMaxLag(nValid, fs, o);
  r.maxLag_s = static_cast<double>(r.maxLag) / fs;
  // Welch's cross spectra on the other core while this one correlates: independent inputs and
  // outputs, so the result does not depend on the scheduling. Each segment's own mean is
  // removed and segments with a gap are left out, so the records need no centring for it.
  // The grid's resolutions (for the budget, unless the records gave theirs) go there too: two
  // more passes over them.
  const std::size_t segment = welchSegmentFor(nValid, r.maxLag);
  struct Beside {
    CrossSpectra spectra;
    double stepX = 0.0, stepY = 0.0;
  };
  auto beside = std::async(std::launch::async, [x, y, yRaw, fs, segment, valid, records] {
    Beside b{gapFreeSpectra(x, y, fs, segment, valid)};
    if (!records) {
      b.stepX = quantisationStep(x);
      b.stepY = quantisationStep(yRaw);
    }
    return b;
  });
  const Correlations c = correlateAndSplit(x, y, meanX, meanY, valid, fs, r.maxLag);
  r.errorCorrelation = c.re;

  r.psd = blackmanTukeyPsd(r.errorCorrelation, fs, o.window);
  r.errorVariance_deg2 = totalArea(r.psd);
  if (r.errorVariance_deg2 <= roundingLevel(c, meanX, meanY)) r.errorVariance_deg2 = 0.0;
  r.errorRms_deg = std::sqrt(r.errorVariance_deg2);
  const double sumSquares = centredErrorSquares(x, y, meanX, meanY, valid);
  r.sampleRms_deg = std::sqrt(sumSquares / static_cast<double>(nValid));
  setBand(r, o);
  setConfidenceInterval(r, c.split, o.confidence);
  const Beside b = beside.get();
  setSpectralCrossChecks(r, b.spectra, c);
  r.diagnostics = diagnose(r.psd, r.errorVariance_deg2, o);
  const RecordInputs grid{0.0, b.stepX, b.stepY};
  const RecordInputs& known = records ? *records : grid;
  const UncertaintyInputs inputs{o.referenceUncertainty_deg,
                                 o.timeUncertainty_s,
                                 known.interpolationPassband_hz,
                                 known.referenceResolution_deg,
                                 known.deviceResolution_deg,
                                 o.targetReproduction,
                                 o.restNoise};
  r.uncertainty = makeBudget(r, inputs, o.confidence);
  r.dynamicBias_deg = r.bias_deg;
  r.dynamicBiasUncertainty_deg = r.biasUncertainty_deg;
  setTotalError(r);
  return r;
}

}  // namespace

AnalysisResult analyzeDynamicError(std::span<const double> x, std::span<const double> y,
                                   double sampleRateHz, const AnalysisOptions& options,
                                   std::span<const std::uint8_t> valid) {
  return analyze(x, y, sampleRateHz, options, valid, nullptr);
}

AnalysisResult analyzeDynamicError(std::span<const double> x, std::span<const double> y,
                                   double sampleRateHz, const AnalysisOptions& options,
                                   std::span<const std::uint8_t> valid,
                                   const RecordInputs& records) {
  return analyze(x, y, sampleRateHz, options, valid, &records);
}

void applyStaticOffset(AnalysisResult& r, const StaticOffset& rest,
                       std::optional<double> motionMean) {
  r.staticOffset = rest;
  r.dynamicBias_deg = motionMean.value_or(r.bias_deg) - rest.offset_deg;
  r.dynamicBiasUncertainty_deg = std::hypot(r.biasUncertainty_deg, rest.uncertainty_deg);
  setTotalError(r);
}

void setTotalError(AnalysisResult& r) {
  const double b = r.dynamicBias_deg, s = r.errorRms_deg;
  r.totalError_deg = std::hypot(b, s);
  if (!(r.totalError_deg > 0)) {
    r.totalErrorUncertainty_deg =
        std::hypot(r.dynamicBiasUncertainty_deg, r.uncertainty.combined_deg);
    return;
  }
  r.totalErrorUncertainty_deg =
      std::hypot(b * r.dynamicBiasUncertainty_deg, s * r.uncertainty.combined_deg) /
      r.totalError_deg;
}

}  // namespace rb::dsp
