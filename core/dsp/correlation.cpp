#include "dsp/correlation.h"

#include <algorithm>

#include "dsp/error.h"
#include "dsp/fft.h"

namespace rb::dsp {
namespace {

// Lags 0..maxLag of an unnormalised circular correlation, scaled to the biased estimate.
std::vector<double> positiveLags(std::span<const double> circular, std::size_t maxLag,
                                 double scale) {
  std::vector<double> r(maxLag + 1);
  for (std::size_t k = 0; k <= maxLag; ++k) r[k] = circular[k] * scale;
  return r;
}

std::vector<double> negativeLags(std::span<const double> circular, std::size_t maxLag,
                                 double scale) {
  const std::size_t n = circular.size();
  std::vector<double> r(maxLag + 1);
  r[0] = circular[0] * scale;
  for (std::size_t k = 1; k <= maxLag; ++k) r[k] = circular[n - k] * scale;
  return r;
}

// The inverse transform of conj(A) B, computed in the plan's own buffers; the view stays
// valid until the next transform.
std::span<const double> inverseOfProduct(RealFft& fft, std::span<const Complex> a,
                                         std::span<const Complex> b) {
  const auto product = fft.spectrumBuffer();
  for (std::size_t i = 0; i < product.size(); ++i) {
    const double ar = a[i].real(), ai = a[i].imag(), br = b[i].real(), bi = b[i].imag();
    product[i] = Complex(ar * br + ai * bi, ar * bi - ai * br);
  }
  fft.executeInverse();
  return fft.realBuffer();
}

}  // namespace

std::vector<double> CorrelationSet::errorCorrelation() const {
  std::vector<double> re(rx.size());
  for (std::size_t k = 0; k < re.size(); ++k) re[k] = ry[k] + rx[k] - rxy[k] - ryx[k];
  return re;
}

Correlator::Correlator(std::size_t length, std::size_t maxLag, std::size_t minFftLength)
    : length_(length), maxLag_(maxLag) {
  if (length < 2) throw Error("Correlator(): records need at least 2 samples");
  if (maxLag >= length) throw Error("Correlator(): maximum lag must be below the record length");
  // Zero-padding to >= N + M keeps lags 0..M free of circular wrap-around.
  fft_ = std::make_unique<RealFft>(fastFftLength(std::max(length + maxLag + 1, minFftLength)));
}

Correlator::~Correlator() = default;

std::size_t Correlator::fftLength() const {
  return fft_->size();
}

CorrelationSet Correlator::correlate(std::span<const double> x, std::span<const double> y,
                                     double xOffset, double yOffset) {
  if (x.size() != length_ || y.size() != length_)
    throw Error("Correlator::correlate(): record length differs from the planned length");
  fft_->forward(x, fx_, xOffset);
  fft_->forward(y, fy_, yOffset);
  const double scale = 1.0 / (static_cast<double>(fft_->size()) * static_cast<double>(length_));
  CorrelationSet set;
  set.rx = positiveLags(inverseOfProduct(*fft_, fx_.span(), fx_.span()), maxLag_, scale);
  set.ry = positiveLags(inverseOfProduct(*fft_, fy_.span(), fy_.span()), maxLag_, scale);
  // conj(X) Y is the transform of sum_n x(n) y(n+k); its negative lags give R_yx.
  const auto circular = inverseOfProduct(*fft_, fx_.span(), fy_.span());
  set.rxy = positiveLags(circular, maxLag_, scale);
  set.ryx = negativeLags(circular, maxLag_, scale);
  return set;
}

std::vector<double> Correlator::autocorrelate(std::span<const double> x) {
  if (x.size() != length_)
    throw Error("Correlator::autocorrelate(): record length differs from the planned length");
  std::vector<Complex> fx;
  fft_->forward(x, fx);
  for (auto& c : fx) c = std::norm(c);
  std::vector<double> circular;
  fft_->inverse(fx, circular);
  return positiveLags(circular, maxLag_,
                      1.0 / (static_cast<double>(fft_->size()) * static_cast<double>(length_)));
}

}  // namespace rb::dsp
