#pragma once
// Multisine stand programs from a target roll spectrum.
//
//  1. The synthesis band is the target's band holding `bandShare` of its variance, clipped to
//     the stand's band [minFrequency_hz, maxFrequency_hz]; the target's variance outside the
//     stand's band is lost (a warning says how much).
//  2. Harmonics sit on the whole-cycle grid f = m / T, T = duration_s - 2 ramp_s the steady part
//     between the ramps: every harmonic makes a whole number of cycles over the steady part (and
//     the motion repeats with period T), so its analysis has no leakage. The grid lines of the
//     band are split into N contiguous bands of (nearly) equal width; each band carries one
//     harmonic, at the line nearest the band's variance centroid, with amplitude
//     A = sqrt(2 V_band), so the band's variance equals the target's. The two edge bands also
//     take the target's tails inside the stand's band, so the total variance is kept.
//  3. Phases: random (uniform, seeded, reproducible) or minimum crest factor (Schroeder's
//     phases, then iterative clipping on the signal whose limit binds).
//  4. Limit check on the sampled motion with ramps (program_eval.h). If a limit binds: first the
//     crest factor is lowered (clipping on that quantity), then the amplitudes are scaled down
//     with a warning, or the program is refused (SynthesisRefused) when scaling is not allowed
//     or would cost more than maxScaleLoss_db.
//  5. Prediction: the periodogram of the program's steady part (a waveform program: all of it),
//     summed over each band, against the target's band variance: error in dB =
//     10 log10(predicted / target). Peaks are those of the whole program, ramps included.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "dsp/error.h"
#include "dsp/spectrum.h"
#include "program/program_eval.h"
#include "program/stand_program.h"

namespace rb::program {

enum class PhaseMethod { Random, MinimumCrest };

struct SynthesisOptions {
  std::size_t harmonics = 48;  // N, 1 <= N <= 2000 (and <= grid lines in the band)
  double duration_s = 900.0;   // whole program incl. ramps, > 0
  double ramp_s = 10.0;        // cosine ramp in and out, 0 <= 2 ramp_s < duration_s
  double bandShare = 0.99;     // share of the target's variance in the synthesis band
  // Random by default: the motion's crest factor is then that of a Gaussian sea, as at sea; the
  // program records the method and the seed (StandProgram::phases).
  PhaseMethod phases = PhaseMethod::Random;
  std::uint64_t seed = 1;                // random phases (< 2^53: stored in JSON as a number)
  std::size_t clippingIterations = 200;  // iterative-clipping passes, >= 0
  bool allowScaling = true;              // false: refuse when a limit binds after crest reduction
  double maxScaleLoss_db = 20.0;         // refuse when scaling would lower the level more than this
  double limitMargin = 0.01;             // peaks are kept below (1 - margin) x limit, 0 <= m < 0.5
};

// One band of the comparison of the predicted program with the target.
struct BandComparison {
  double low_hz = 0.0, high_hz = 0.0;
  double target_deg2 = 0.0;     // target variance in the band
  double predicted_deg2 = 0.0;  // the program's variance in the band
  double error_db = 0.0;        // 10 log10(predicted / target)
};

struct Prediction {
  dsp::Spectrum spectrum;  // periodogram of the steady part, deg^2/Hz
  std::vector<BandComparison> bands;
  double bandErrorDbMax = 0.0;  // max |error_db|
  double rms_deg = 0.0;         // of the steady part
  MotionPeaks peaks;
  double crestFactor = 0.0;  // peak angle / RMS angle over the steady part
};

struct SynthesisResult {
  StandProgram program;  // fidelity filled from the prediction
  Prediction prediction;
  std::vector<double> bandEdges_hz;  // N + 1 edges of the synthesis bands
};

// A refusal: the target cannot be reproduced within the stand's limits; what() says why, and
// the figures let a GUI state it in the operator's language.
class SynthesisRefused : public rb::Error {
 public:
  enum class Quantity { Angle, Rate, Acceleration };
  SynthesisRefused(const std::string& what, Quantity quantity, double peakRatio, double over_db,
                   std::optional<double> maxScaleLoss_db)
      : rb::Error(what),
        quantity(quantity),
        peakRatio(peakRatio),
        over_db(over_db),
        maxScaleLoss_db(maxScaleLoss_db) {}
  Quantity quantity;
  double peakRatio;  // the binding peak over its limit
  double over_db;
  std::optional<double> maxScaleLoss_db;  // nullopt: scaling was not allowed at all
};

// target: one-sided PSD in deg^2/Hz (e.g. RecordSpectrum::psd or rollSpectrum()).
// Throws rb::Error for bad options or an empty target, SynthesisRefused as above.
SynthesisResult synthesizeProgram(const dsp::Spectrum& target, const StandLimits& limits,
                                  const SynthesisOptions& options = {});

// The limit step shared by synthesis, waveform programs and equalisation: when the program's
// sampled motion (checkRate) exceeds (1 - limitMargin) x a limit, scale it down with a warning in
// program.fidelity (scaled = true), or throw SynthesisRefused saying which limit and by how much.
struct FitOptions {
  bool allowScaling = true;
  double maxScaleLoss_db = 20.0;
  double limitMargin = 0.01;
};
void fitWithinLimits(StandProgram& program, const StandLimits& limits,
                     const FitOptions& options = {});

// The prediction of any program against band targets: bands[i] spans edges[i]..edges[i+1],
// target variance from `target`. The check rate is checkRate(program).
Prediction predictProgram(const StandProgram& program, const dsp::Spectrum& target,
                          const std::vector<double>& bandEdges_hz);

// Peak angle / RMS angle of a multisine without ramps (the crest factor of its steady part);
// period_s: a common period of the harmonics (the steady part T of a synthesised program).
double crestFactor(const std::vector<Harmonic>& harmonics, double period_s);
// The steady part of a program: T = duration_s - 2 ramp_s.
double steadyPeriod(const StandProgram& program);

// Peak of each quantity relative to its limit (1 = at the limit).
struct LimitUse {
  double angle = 0.0, rate = 0.0, acc = 0.0;
  double worst() const;
};
LimitUse limitUse(const MotionPeaks& peaks, const StandLimits& limits);
// Throws rb::Error when a limit is not positive or the band is empty.
void validateLimits(const StandLimits& limits);

}  // namespace rb::program
