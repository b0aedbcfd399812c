#pragma once
// Sea (wave elevation) spectra. Units: frequency f in Hz, density S(f) in m^2/Hz, one-sided;
// S(f) = 2 pi S(omega). References: ITTC (1978) 15th ITTC Seakeeping Committee; DNV-RP-C205
// (2010) "Environmental conditions and environmental loads", sec. 3.5.5.
//
//  Pierson-Moskowitz (ITTC two-parameter form), with omega_p = 2 pi / Tp:
//    S(omega) = 5/16 Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega / omega_p)^-4),
//    exactly m0 = Hs^2 / 16, and Tz = Tp / (5/4 * pi)^(1/4) = 0.7104 Tp.
//  JONSWAP (DNV-RP-C205 3.5.5.1):
//    S_J(omega) = A_gamma S_PM(omega) gamma^exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)),
//    sigma = 0.07 (omega <= omega_p) or 0.09, A_gamma = 1 - 0.287 ln(gamma). RollBench replaces
//    the approximate A_gamma by the exact factor computed numerically, so that m0 = Hs^2/16 for
//    every gamma (A_gamma itself is within 1 % for 1 <= gamma <= 7).
#include <vector>

namespace rb::program {

enum class SeaModel { PiersonMoskowitz, Jonswap };

struct SeaState {
  SeaModel model = SeaModel::Jonswap;
  double significantHeight_m = 2.0;  // Hs > 0
  double peakPeriod_s = 10.0;        // Tp > 0
  double gamma = 3.3;                // peak enhancement, 1 <= gamma <= 10 (JONSWAP only)
};

// Tp of the PM spectrum with zero-crossing period Tz (s).
double pmPeakPeriodFromZeroCrossing(double tz_s);

class SeaSpectrum {
 public:
  // Throws rb::Error for Hs, Tp or gamma out of range.
  explicit SeaSpectrum(const SeaState& state);
  const SeaState& state() const { return state_; }
  // Wave elevation density at f_hz >= 0, m^2/Hz.
  double density(double f_hz) const;
  // JONSWAP's normalising factor (1 for PM); compare with 1 - 0.287 ln(gamma).
  double normalisation() const { return norm_; }

 private:
  double shape(double f_hz) const;  // density before the normalising factor
  SeaState state_;
  double norm_ = 1.0;
};

}  // namespace rb::program
