#pragma once
// Welch's averaged, modified periodogram: Hann-windowed segments with 50 % overlap,
// each segment's mean removed. One-sided densities in unit^2/Hz:
//   G_xx(f_j) = c |X_j|^2,  G_xy(f_j) = c conj(X_j) Y_j,  c = 2 / (fs sum w^2), halved at DC and
//   Nyquist, averaged over segments. H = G_xy / G_xx is the response of y to x.
#include <complex>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "dsp/spectrum.h"

namespace rb::dsp {

struct CrossSpectra {
  std::vector<double> frequency_hz;
  std::vector<double> gxx, gyy;
  std::vector<std::complex<double>> gxy;
  std::size_t segments = 0;
  std::size_t segmentLength = 0;
};

// segmentLength : samples per segment, 8 <= segmentLength <= x.size()
Spectrum welchPsd(std::span<const double> x, double sampleRateHz, std::size_t segmentLength);
// valid : empty, or 1 per usable sample; segments holding an invalid sample are left out.
// Throws rb::Error when no segment is left.
CrossSpectra welchCrossSpectra(std::span<const double> x, std::span<const double> y,
                               double sampleRateHz, std::size_t segmentLength,
                               std::span<const std::uint8_t> valid = {});
// Whether samples [start, start + length) are all valid (an empty mask: all are).
bool segmentIsClean(std::span<const std::uint8_t> valid, std::size_t start, std::size_t length);

// A segment length for a record of n samples aiming at about `segments` 50 %-overlapped segments.
std::size_t welchSegmentLength(std::size_t n, std::size_t segments = 8);

}  // namespace rb::dsp
