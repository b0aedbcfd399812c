#pragma once
// Least-squares fits of sines at known frequencies (the linearity stage and equalisation).
//   x(t) ~ c + d (t - t_mid) + sum_k [a_k sin(2 pi f_k t) + b_k cos(2 pi f_k t)],
// t = i / rate_hz (seconds from the series' first sample, so phases of records on one grid
// compare directly), over the samples with t >= settling_s, and — when one frequency is
// fitted — over the largest whole number of its cycles after the settling time (and before
// until_s when set).
// A sine A sin(2 pi f t + phi) has A = |a + j b| and phi = atan2(b, a).
//
// For the uncertainty of a component (linearity.h) each fit also keeps what its (a, b) scatter
// needs: the 2 x 2 block of (A^T A)^-1 of the design matrix A (the least-squares covariance per
// unit variance of a white residual), and the residual's discrete Fourier transform at the
// kNeighbourBins frequencies f +- k/T nearest to f (T the fitted span) that are neither 0, 1/T,
// nor within half a bin of a fitted frequency or of its harmonics 2..thdHarmonics. Each value is
// divided by sqrt(N (1 - h)), h the fraction of that frequency the fit removed from the residual
// (its leverage), so that the mean of |r_k|^2 is an unbiased estimate of the residual's spectral
// level at f per sample (sigma^2 for white noise). docs/method.md, "Linearity".
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

#include "dsp/series.h"

namespace rb::program {

struct SineFitOptions {
  double settling_s = 0.0;       // skipped at the start, >= 0
  bool fitDrift = true;          // also fit a linear drift d (on by default: an unfitted drift
                                 // leaks into the sine over a span that is not symmetric)
  std::size_t thdHarmonics = 5;  // THD over harmonics 2..thdHarmonics (single-frequency fit)
  double until_s = 0.0;          // > 0: samples at t >= until_s are left out (the ramp out)
  // fitSines: also each component's residual spectrum and THD (fitSine always has them); off by
  // default, their cost grows with the square of the number of frequencies (equalisation).
  bool componentStatistics = false;
};

// Neighbouring frequencies kept per component (12 on each side where the spectrum allows): the
// spectral level from them has 2 x 24 = 48 degrees of freedom, so k = 2 covers about 95 %.
inline constexpr std::size_t kNeighbourBins = 24;

struct SineComponent {
  double frequency_hz = 0.0;
  double amplitude = 0.0;
  double phase_rad = 0.0;  // of sin(2 pi f t + phase), t from the series' first sample
  double unitVarSin = 0.0, unitCovSinCos = 0.0, unitVarCos = 0.0;  // block of (A^T A)^-1
  std::vector<std::complex<double>> residualSpectrum;  // normalised DFT of the residual, above
  double thd = 0.0;  // sqrt(sum_h A_h^2) / A of harmonics 2.. fitted with it; 0: none
};

struct SineFit {
  std::vector<SineComponent> components;
  double offset = 0.0;       // c, at the middle of the fitted span
  double drift_per_s = 0.0;  // d
  double residualRms = 0.0;  // RMS of the residual of the fit (harmonics included: they are
                             // fitted with the fundamentals for the THD, then counted back in)
  double thd = 0.0;          // sqrt(sum_h A_h^2) / A_1 of harmonics 2.. (single frequency only)
  double start_s = 0.0, end_s = 0.0;  // the fitted span, from the series' first sample
  double cycles = 0.0;                // cycles of the lowest frequency in the span
  std::size_t samples = 0;
};

// One frequency, whole cycles after settling. Throws rb::Error when less than one whole cycle
// (or fewer than 8 samples) remains, or f >= rate / 2.
SineFit fitSine(const dsp::UniformSeries& x, double frequency_hz,
                const SineFitOptions& options = {});

// Several frequencies at once, over everything after settling (the caller chooses a span of
// whole cycles of all of them, e.g. a multiple of the common period). With componentStatistics,
// each component's thd is estimated from its harmonics 2..thdHarmonics when none of them falls
// within half a bin of a fitted frequency or of another harmonic (0 otherwise: they cannot be
// told apart), and its residualSpectrum is kept.
SineFit fitSines(const dsp::UniformSeries& x, std::span<const double> frequencies_hz,
                 const SineFitOptions& options = {});

// Phase wrapped into (-pi, pi].
double wrapPhase(double phase_rad);

}  // namespace rb::program
