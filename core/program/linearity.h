#pragma once
// Stage 1 of the method: is the sensor's channel linear? (DESIGN.md sec. 1.)
// For a harmonic run at period T, the stand's reference x and the sensor's output y are fitted
// with a sine at f = 1/T (sine_fit.h); the gain is K = |Y| / |X| and the phase
// phase_deg = arg Y - arg X, wrapped to (-180, 180] (negative: the sensor lags the stand).
// A point passes when |K - 1| <= tolerance. The paper's grid: T = 3, 5, 7, 10 s and amplitudes
// 2, 5, 10 deg; its inclinometer gave K = 0.990..0.998.
//
// Each point carries the standard uncertainties u(K) and u(phase) (JCGM 100:2008, 5.2): the
// covariance of the four sine coefficients of the reference and device fits is the fits'
// (A^T A)^-1 scaled by the residuals' spectral levels (and cross-spectrum) next to the frequency
// (sine_fit.h), so a coloured residual counts with its effective number of independent samples,
// not N; K and phase follow by the law of propagation. Its decision (uncertainty.h, guarded
// acceptance with U = 2u) says pass, fail or "no statement" where |K - 1| is within U of the
// tolerance. docs/method.md, "Linearity".
//
// The faster variant runs one multisine per amplitude carrying all the periods at once on a
// common whole-cycle grid (duration a multiple of the periods' least common multiple); every
// period is then fitted in one least-squares solve. Its tones are moved onto that grid so that
// no tone's 2nd or 3rd harmonic meets another tone or harmonic (linearityMultisineTones).
#include <cstddef>
#include <vector>

#include "dsp/series.h"
#include "dsp/uncertainty.h"
#include "program/sine_fit.h"
#include "program/stand_program.h"

namespace rb::program {

inline const std::vector<double> kLinearityPeriods_s{3.0, 5.0, 7.0, 10.0};
inline const std::vector<double> kLinearityAmplitudes_deg{2.0, 5.0, 10.0};

struct LinearityPoint {
  double period_s = 0.0;
  double amplitude_deg = 0.0;  // nominal amplitude of the run
  double gain = 0.0;           // K
  double phase_deg = 0.0;
  double residual_deg = 0.0;                     // RMS residual of the device fit
  double thd = 0.0;                              // of the device output
  double amplitudeReference_deg = 0.0;           // fitted |X|
  double amplitudeDevice_deg = 0.0;              // fitted |Y|
  bool pass = false;                             // |K - 1| <= tolerance
  double uGain = 0.0;                            // standard uncertainty of K; 0: not known
  double uPhase_deg = 0.0;                       // standard uncertainty of the phase
  double uDof = 0.0;                             // degrees of freedom of both (0: not known)
  dsp::Decision decision = dsp::Decision::Fail;  // guarded acceptance on |K - 1|, U = 2 uGain
};

// The coverage factor of the linearity points' expanded uncertainty U = k u (about 95 % at the
// fits' 48 degrees of freedom).
inline constexpr double kLinearityCoverageFactor = 2.0;

struct LinearityTable {
  double tolerance = 0.01;  // on |K - 1|
  std::vector<LinearityPoint> points;
  double gainMean = 0.0, gainStd = 0.0;  // sample std (n - 1) of K over the points
  bool pass = false;                     // every point passes
  // Fail when a point fails, pass when every one passes, otherwise no statement.
  dsp::Decision decision = dsp::Decision::Fail;
};

// One harmonic run. reference and device on one uniform grid (dsp::alignRecords).
// Throws rb::Error for mismatched records or too short a run.
LinearityPoint measureLinearity(const dsp::UniformSeries& reference,
                                const dsp::UniformSeries& device, double period_s,
                                double nominalAmplitude_deg, const SineFitOptions& options = {},
                                double tolerance = 0.01);

// One multisine run of makeLinearityMultisine(periods_s, ...): one point per tone
// (linearityMultisineTones), its period_s the tone's own. The span after settling (and before
// options.until_s) is cut to whole multiples of the common period. Each point's amplitude_deg is
// its tone's nominal amplitude, toneAmplitudes_deg[k] (the program's harmonics, in the order of
// periods_s), or the tone's fitted reference amplitude when toneAmplitudes_deg is empty. thd is
// from the tone's 2nd and 3rd harmonics (thdHarmonics = 3 unless set lower), which the tones'
// grid keeps off every other tone and harmonic; intermodulation products of a nonlinear device
// landing on those frequencies count in it.
std::vector<LinearityPoint> measureMultisineLinearity(
    const dsp::UniformSeries& reference, const dsp::UniformSeries& device,
    const std::vector<double>& periods_s, const std::vector<double>& toneAmplitudes_deg = {},
    const SineFitOptions& options = {}, double tolerance = 0.01, double commonPeriod_s = 0.0);

// The steady part of a harmonic run whose RUN went at runStart_s (recording time): after the
// ramp in and settle_s more, whole periods up to the start of the ramp out. A fit over the ramps
// would weigh a lagging sensor's late envelope and bias K upwards. Throws rb::Error when not
// one whole period is left.
struct TimeSpan {
  double from_s = 0.0, to_s = 0.0;
};
TimeSpan steadySpan(const StandProgram& program, double runStart_s, double period_s,
                    double settle_s);

// Pass/fail and decision of each point and of the table; mean and std of K.
LinearityTable makeLinearityTable(std::vector<LinearityPoint> points, double tolerance = 0.01);
// The decisions alone, of each point and of the table, at the table's tolerance.
void decideLinearity(LinearityTable& table);

// The rest step before stage 1 (issue 15): the stand holds still at 0 deg for duration_s > 0,
// a waveform of zeros at 1 Hz (no motion; the drivers' safety - stop ramp on abort, alarm or
// exit - applies to it as to any run). Throws rb::Error on a duration that is not positive.
StandProgram makeRestProgram(double duration_s, const StandLimits& limits);

// A harmonic run: amplitude_deg at 1/period_s for `cycles` whole cycles in the steady part
// between the ramps.
// Throws rb::Error when it exceeds the limits.
StandProgram makeHarmonicProgram(double period_s, double amplitude_deg, std::size_t cycles,
                                 double ramp_s, const StandLimits& limits);
// The multisine run of the fast variant: one tone per period (linearityMultisineTones) at equal
// amplitudes, Schroeder phases, scaled so that its peak angle is peakAmplitude_deg, lasting
// `repeats` common periods plus the ramps. Throws rb::Error when the periods have no common
// period within 3600 s, or limits.
StandProgram makeLinearityMultisine(const std::vector<double>& periods_s, double peakAmplitude_deg,
                                    std::size_t repeats, double ramp_s, const StandLimits& limits,
                                    double commonPeriod_s = 0.0);
// The least common multiple of periods given to 1 ms, in s.
double commonPeriod(const std::vector<double>& periods_s);

// The multisine's tones: each period's nearest frequency m / T_c on the grid of the common period
// T_c, the lowest first; a tone whose 1st..3rd harmonic would equal a lower tone's 1st..3rd
// harmonic (h m = g m_i, h, g in 1..3) moves by the fewest grid steps (down first) until none
// does. For 3, 5, 7, 10 s (T_c = 210 s, m = 70, 42, 30, 21) the 5 s tone, m = 42 = 2 x 21, moves
// to m = 41 (5.122 s). frequencies_hz is in the order of periods_s.
// commonPeriod_s > 0 sets a shorter grid than the least common multiple (every tone then lies
// within half a grid step of its period's frequency, or moves as above): 70 s puts 3, 5, 7, 10 s
// on m = 23, 13, 10, 7 (3.043, 5.385, 7, 10 s; the 5 s tone's m = 14 = 2 x 7 moves down), a
// third of the 210 s run. It must be at least the longest period. makeLinearityMultisine and
// measureMultisineLinearity take it too; both must be given the same.
struct MultisineTones {
  double commonPeriod_s = 0.0;
  std::vector<double> frequencies_hz;
};
MultisineTones linearityMultisineTones(const std::vector<double>& periods_s,
                                       double commonPeriod_s = 0.0);

}  // namespace rb::program
