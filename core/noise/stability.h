#pragma once
// A sensor's noise at rest: a deviation over a set of taus with Stable32's noise identification
// and 68.3 % confidence intervals, and the IEEE Std 952 / 1554 noise model fitted to it.
#include <optional>
#include <string>
#include <vector>

#include "noise/deviations.h"
#include "noise/noise_id.h"

namespace rb::noise {

struct StabilityOptions {
  Deviation deviation = Deviation::Oadev;
  DataKind data = DataKind::Frequency;  // an angle record at rest is frequency-like
  TauSet taus = TauSet::Octave;
  double tau0_s = 1.0;
  double confidence = 0.68268949213708585;
  std::optional<int> fixedAlpha;  // the noise type when known (+2..-4); else identified per tau
};

struct StabilityPoint {
  int m = 0;
  double tau_s = 0, sigma = 0;
  long n = 0;
  int alpha = 0;
  NoiseIdMethod noiseId = NoiseIdMethod::Lag1Acf;  // Given when the type was fixed
  double edf = 0;
  double lower = 0, upper = 0;  // NaN when no interval could be formed (too few terms)
};

// IEEE Std 952-1997 annex C / 1554-2005: sigma^2(tau) = N^2/tau + (2 ln 2/pi) B^2 + K^2 tau/3,
// in the units of the frequency-like data (for an angle: white angle noise N in deg s^1/2,
// bias instability B in deg, random walk K in deg/s^1/2). Fitted to the Allan variances by
// weighted least squares (weights edf/(2 sigma^4), the variance of a variance estimate), each
// coefficient non-negative; a term the data do not support is absent (nullopt).
struct NoiseModel {
  std::optional<double> white, biasInstability, randomWalk;
  double biasInstabilityTau_s = 0;  // where the measured deviation is lowest
  double minimumSigma = 0;
  std::size_t pointsFitted = 0;
};

struct StabilityResult {
  std::vector<StabilityPoint> points;
  NoiseModel model;
  std::size_t samples = 0;
};

// data: the record (frequency-like or phase); throws rb::Error when it is too short (< 16 samples)
// or not finite.
StabilityResult analyzeStability(const std::vector<double>& data, const StabilityOptions& options);

NoiseModel fitNoiseModel(const std::vector<StabilityPoint>& points);

}  // namespace rb::noise
