#pragma once
// Least-squares fits of sines at known frequencies (the linearity stage and equalisation).
//   x(t) ~ c + d (t - t_mid) + sum_k [a_k sin(2 pi f_k t) + b_k cos(2 pi f_k t)],
// t = i / rate_hz (seconds from the series' first sample, so phases of records on one grid
// compare directly), over the samples with t >= settling_s, and — when one frequency is
// fitted — over the largest whole number of its cycles after the settling time (and before
// until_s when set).
// A sine A sin(2 pi f t + phi) has A = |a + j b| and phi = atan2(b, a).
#include <cstddef>
#include <span>
#include <vector>

#include "dsp/series.h"

namespace rb::program {

struct SineFitOptions {
  double settling_s = 0.0;       // skipped at the start, >= 0
  bool fitDrift = false;         // also fit a linear drift d
  std::size_t thdHarmonics = 5;  // THD over harmonics 2..thdHarmonics (single-frequency fit)
  double until_s = 0.0;          // > 0: samples at t >= until_s are left out (the ramp out)
};

struct SineComponent {
  double frequency_hz = 0.0;
  double amplitude = 0.0;
  double phase_rad = 0.0;  // of sin(2 pi f t + phase), t from the series' first sample
};

struct SineFit {
  std::vector<SineComponent> components;
  double offset = 0.0;       // c, at the middle of the fitted span
  double drift_per_s = 0.0;  // d
  double residualRms = 0.0;  // RMS of the residual of the fit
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
// whole cycles of all of them, e.g. a multiple of the common period).
SineFit fitSines(const dsp::UniformSeries& x, std::span<const double> frequencies_hz,
                 const SineFitOptions& options = {});

// Phase wrapped into (-pi, pi].
double wrapPhase(double phase_rad);

}  // namespace rb::program
