#pragma once
// Biased auto- and cross-correlation estimates by FFT (never the O(N*M) double loop).
//   R_x(k)  = 1/N sum_n x(n) x(n+k)
//   R_xy(k) = 1/N sum_n x(n) y(n+k)      (y lags x by k samples)
//   R_yx(k) = 1/N sum_n y(n) x(n+k) = R_xy(-k)
// Inputs are used as given: remove the means first for covariances.
#include <complex>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "dsp/fft.h"

namespace rb::dsp {

struct CorrelationSet {
  std::vector<double> rx, ry, rxy, ryx;  // lags 0..maxLag
  // Error correlation by eq. (2): R_e = R_y + R_x - R_xy - R_yx.
  std::vector<double> errorCorrelation() const;
};

class Correlator {
 public:
  // length : samples per record; maxLag : largest lag, 0 <= maxLag < length;
  // minFftLength : pad at least this far (the result does not depend on it, tests check so)
  Correlator(std::size_t length, std::size_t maxLag, std::size_t minFftLength = 0);
  ~Correlator();
  Correlator(const Correlator&) = delete;
  Correlator& operator=(const Correlator&) = delete;

  std::size_t fftLength() const;
  // xOffset, yOffset : subtracted from every sample of x, y (their means, for covariances).
  CorrelationSet correlate(std::span<const double> x, std::span<const double> y,
                           double xOffset = 0.0, double yOffset = 0.0);
  std::vector<double> autocorrelate(std::span<const double> x);

 private:
  std::size_t length_;
  std::size_t maxLag_;
  std::unique_ptr<RealFft> fft_;
  SpectrumBuffer fx_, fy_;  // kept across calls: no n-sized allocations
};

}  // namespace rb::dsp
