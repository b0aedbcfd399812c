#pragma once
// Where the error lives: drift below a cut-off, noise above the working band, and peaks.
#include "dsp/dynamic_error.h"

namespace rb::dsp {

// The largest peaks of the PSD: a local maximum's area between its neighbouring minima, as a
// share of the total; at most maxPeaks with share >= minShare, largest first. The frequency is
// refined by a parabola through the three grid points around the maximum.
std::vector<ErrorPeak> findErrorPeaks(const Spectrum& psd, double totalVariance,
                                      std::size_t maxPeaks = 5, double minShare = 0.05);

Diagnostics diagnose(const Spectrum& psd, double totalVariance, const AnalysisOptions& options);

}  // namespace rb::dsp
