#pragma once
// Power-law noise identification per averaging factor, as Stable32 does it (Riley & Greenhall,
// "Power law noise identification using the lag 1 autocorrelation", 2004): the lag-1
// autocorrelation of the (averaged, detrended, differenced) data when at least 30 points remain,
// else the B1 bias ratio (Barnes) refined by R(n) between white and flicker phase noise.
// alpha is the exponent of the frequency PSD S_y(f) ~ f^alpha: +2 white PM, +1 flicker PM,
// 0 white FM (white angle noise), -1 flicker FM (bias instability), -2 random walk FM, down to -4.
#include <span>

namespace rb::noise {

enum class DataKind { Phase, Frequency };
enum class NoiseIdMethod { Lag1Acf, B1, Given };

struct NoiseId {
  int alpha = 0;             // rounded to the nearest integer noise type
  double alphaEstimate = 0;  // the unrounded estimate (lag-1 ACF only; NaN for B1)
  NoiseIdMethod method = NoiseIdMethod::Lag1Acf;
};

// data: the record as given (phase or frequency-like); m: averaging factor; maxDifferences: 2 for
// the Allan family (alpha >= -2), 3 for the Hadamard family (alpha >= -4). phase: the phase
// record (needed by B1 and R(n)), tau0 its interval.
NoiseId identifyNoise(std::span<const double> data, DataKind kind, std::span<const double> phase,
                      double tau0, int m, int maxDifferences);

const char* noiseIdMethodName(NoiseIdMethod m);

}  // namespace rb::noise
