#pragma once
// Equivalent degrees of freedom of the deviations and their chi-square confidence intervals.
//  - ADEV, OADEV, MDEV, TDEV, HDEV, OHDEV: C. A. Greenhall and W. J. Riley, "Uncertainty of
//    stability variances based on finite differences", Proc. 35th PTTI (2003) — the algorithm
//    Stable32 uses, with its tables 1-3 for long records.
//  - TOTDEV: NIST SP 1065 (Riley 2008) table 11, b N/m - c, for white, flicker and random walk
//    FM; the simple approximations of SP 1065 table 5 otherwise.
#include "noise/deviations.h"

namespace rb::noise {

// alpha: the identified noise type; m: averaging factor; phasePoints: N.
double equivalentDegreesOfFreedom(Deviation d, int alpha, int m, std::size_t phasePoints);

struct Interval {
  double lower = 0, upper = 0;
};

// The two-sided interval of a deviation sigma with edf degrees of freedom at confidence p
// (sigma sqrt(edf / chi2((1+p)/2)), sigma sqrt(edf / chi2((1-p)/2)); SP 1065 eq. 45).
Interval chiSquareInterval(double sigma, double edf, double confidence);

// erf(1/sqrt 2): the "1 sigma" confidence Stable32 reports.
inline constexpr double kOneSigmaConfidence = 0.68268949213708585;

}  // namespace rb::noise
