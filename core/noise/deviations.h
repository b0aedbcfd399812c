#pragma once
// Frequency-stability deviations of a uniformly sampled record (NIST SP 1065, Riley 2008), used
// for a sensor's noise at rest. All take phase-like data x (for an angle sensor: the running
// integral of the angle, deg*s) at interval tau0 and an averaging factor m (tau = m tau0), and
// return the deviation in the units of the frequency-like data (deg for an angle record).
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace rb::noise {

enum class Deviation { Adev, Oadev, Mdev, Tdev, Hdev, Ohdev, Totdev };
enum class TauSet { Octave, Decade, All };

struct DeviationValue {
  double sigma = 0;  // the deviation at tau = m tau0
  long n = 0;        // number of terms summed (as Stable32 reports it)
};

// "adev" ... "totdev"; throws rb::Error for another name.
Deviation deviationFromName(std::string_view name);
const char* deviationName(Deviation d);

// Phase from frequency-like data: x[0] = 0, x[k] = tau0 * (y[0] + ... + y[k-1]); N + 1 points.
std::vector<double> frequencyToPhase(std::span<const double> y, double tau0);

// The deviation at averaging factor m >= 1 of phase data x (x.size() >= minimum for m, see
// maxAveragingFactor). Throws rb::Error naming the deviation when the record is too short.
DeviationValue deviation(Deviation d, std::span<const double> x, double tau0, int m);

// The largest averaging factor the deviation is reported at for N phase points (Stable32's
// octave limits: overlapping estimators and MDEV to (N-1)/4, ADEV and HDEV to (N-1)/5,
// TOTDEV to (N-1)/2).
int maxAveragingFactor(Deviation d, std::size_t phasePoints);
// Averaging factors: octave 1, 2, 4, ...; decade 1, 2, 4, 10, 20, 40, ...; all 1, 2, 3, ...
std::vector<int> averagingFactors(TauSet set, Deviation d, std::size_t phasePoints);

}  // namespace rb::noise
