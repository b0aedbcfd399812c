#pragma once
// The dynamic-error engine (Gryazin & Belova 2023): from the reference x(t) and the device
// output y(t) on one uniform grid to the error correlation function, the error PSD, the
// variance and RMS with a confidence interval, and the diagnostics around them.
// See docs/method.md for every formula used here.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dsp/lag_window.h"
#include "dsp/series.h"
#include "dsp/spectrum.h"
#include "dsp/static_offset.h"
#include "dsp/uncertainty_budget.h"

namespace rb::dsp {

// y_calibrated = (y - offset_deg) / scale: a static calibration measured beforehand.
struct StaticCalibration {
  double offset_deg = 0.0;
  double scale = 1.0;
};

struct AnalysisOptions {
  LagWindow window = LagWindow::TukeyHanning;
  std::optional<double> maxLag_s;          // overrides the rule for M
  double lowestFrequency_hz = 1.0 / 30.0;  // slowest motion of interest (30 s roll period)
  std::optional<Band> workingBand;         // the sensor's working band, if specified
  double driftCutoff_hz = 0.02;            // below: drift (periods over 50 s)
  double noiseCutoff_hz = 1.0;             // above, when no working band: high-frequency noise
  double flagShare = 0.2;                  // a share above this raises a flag
  std::optional<StaticCalibration> calibration;
  double confidence = 0.95;
  // Type B inputs of the uncertainty budget (uncertainty.h).
  double referenceUncertainty_deg = 0.0;     // standard uncertainty of the reference angle
  double timeUncertainty_s = 0.0;            // standard uncertainty of the timing between streams
  std::optional<double> targetReproduction;  // relative RMS error of the reproduced spectrum
  // The sensor's noise at rest (a session's rest run): adds "sensor drift (at rest)".
  std::optional<RestNoise> restNoise;
};

struct ErrorPeak {
  double frequency_hz = 0.0;
  double share = 0.0;  // of the error variance
};

struct Diagnostics {
  double driftShare = 0.0;         // variance below driftCutoff_hz
  double hfNoiseShare = 0.0;       // variance above the working band (or noiseCutoff_hz)
  std::vector<std::string> flags;  // "low-frequency drift", "high-frequency noise"
  std::vector<ErrorPeak> peaks;
};

struct TransferEstimate {
  std::vector<double> frequency_hz;
  std::vector<double> gain, phase_rad, coherence;
};

struct AnalysisResult {
  std::size_t samples = 0;      // valid pairs analysed
  std::size_t gridSamples = 0;  // the grid, gaps included
  double sampleRate_hz = 0.0;
  double duration_s = 0.0;
  double bias_deg = 0.0;  // mean of e after any static calibration

  std::size_t maxLag = 0;  // M, in samples
  double maxLag_s = 0.0;
  LagWindow window = LagWindow::TukeyHanning;

  double errorVariance_deg2 = 0.0;  // area under G(f), equals R_e(0)
  double errorRms_deg = 0.0;
  // The interval of sigma from the sampling variability of D (error_split.h): nu = 2 D^2 / var D.
  double ciLow_deg = 0.0, ciHigh_deg = 0.0;
  double degreesOfFreedom = 0.0;
  double varianceOfVariance_deg4 = 0.0;  // var D^ = residual + cross terms
  double coherentVariance_deg2 = 0.0;    // D_c: the part of e coherent with the motion
  double residualVariance_deg2 = 0.0;    // D_r: the rest
  double residualDof = 0.0;              // nu_r = 2 T (int G_r)^2 / int G_r^2
  double biasUncertainty_deg = 0.0;      // sqrt(G_r(0) / 2T): a mean's, not a variance's
  // The dynamic bias b: the mean error in motion minus the static offset at rest when the
  // records hold a rest span (static_offset.h), the bias itself otherwise; and the total error
  // sqrt(b^2 + sigma^2), its uncertainty from u(b) and u_c(sigma) (uncorrelated: one is a mean,
  // the other a variance of the same error).
  std::optional<StaticOffset> staticOffset;
  double dynamicBias_deg = 0.0, dynamicBiasUncertainty_deg = 0.0;
  double totalError_deg = 0.0, totalErrorUncertainty_deg = 0.0;
  UncertaintyBudget uncertainty;  // GUM budget of sigma (uncertainty.h)
  double sampleRms_deg = 0.0;     // direct, from e itself
  double welchRms_deg = 0.0;      // area under the Welch PSD of e

  std::optional<Band> band;
  double bandVariance_deg2 = 0.0, bandRms_deg = 0.0;
  double shareBelowBand = 0.0, shareAboveBand = 0.0;

  double latency_s = 0.0;
  double motionVariance_deg2 = 0.0;  // sum |H-1|^2 G_xx df over coherent bins
  double noiseVariance_deg2 = 0.0;   // the rest
  double motionShare = 0.0;

  Diagnostics diagnostics;
  Spectrum psd;           // G(f), deg^2/Hz
  Spectrum welchPsd;      // Welch cross-check of e
  Spectrum referencePsd;  // Welch G_xx of the reference (the motion's and its rate's RMS)
  TransferEstimate transfer;
  std::vector<double> errorCorrelation;  // R_e(k), k = 0..M, deg^2
};

// The rule for the correlation interval M (docs/method.md):
//   M = min( ceil(2 / (f_low dt)), floor(N / 10) ), and at least min(16, N - 1).
// Two periods of the slowest motion resolve it; a tenth of the record keeps the
// estimate's degrees of freedom high (about 2.7 N / M for Tukey-Hanning).
std::size_t chooseMaxLag(std::size_t samples, double sampleRateHz, double lowestFrequencyHz);

// x : reference angle, y : device angle, on one grid at sampleRateHz (deg).
// valid : empty, or 1 for each measured pair and 0 inside a gap (AlignedPair::valid): the means,
// the correlations (over the valid pairs of each lag) and the Welch segments use valid pairs
// only, so a gap never enters the error.
// Throws rb::Error on unusable input (fewer than 32 valid samples, non-finite values, ...).
AnalysisResult analyzeDynamicError(std::span<const double> x, std::span<const double> y,
                                   double sampleRateHz, const AnalysisOptions& options = {},
                                   std::span<const std::uint8_t> valid = {});

// What aligned records know and their grid does not, for the uncertainty budget: the
// interpolator's passband and the raw records' own resolutions (quantisationStep of each).
struct RecordInputs {
  double interpolationPassband_hz = 0.0;
  double referenceResolution_deg = 0.0, deviceResolution_deg = 0.0;
};
// As above, the budget made with `records` instead of the grid's resolutions (which are then
// not measured: two passes over the records fewer).
AnalysisResult analyzeDynamicError(std::span<const double> x, std::span<const double> y,
                                   double sampleRateHz, const AnalysisOptions& options,
                                   std::span<const std::uint8_t> valid,
                                   const RecordInputs& records);

// The dynamic bias against a static offset measured at rest, then the total error again:
// b = motionMean - offset, motionMean the mean error in motion when the analysed records hold
// the rest spans themselves (else the bias: the records are all motion).
void applyStaticOffset(AnalysisResult& result, const StaticOffset& rest,
                       std::optional<double> motionMean = std::nullopt);
// The total error and its uncertainty from the dynamic bias and sigma's budget.
void setTotalError(AnalysisResult& result);

}  // namespace rb::dsp
