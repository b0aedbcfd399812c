#pragma once
// Stage 1 of the method: is the sensor's channel linear? (DESIGN.md sec. 1.)
// For a harmonic run at period T, the stand's reference x and the sensor's output y are fitted
// with a sine at f = 1/T (sine_fit.h); the gain is K = |Y| / |X| and the phase
// phase_deg = arg Y - arg X, wrapped to (-180, 180] (negative: the sensor lags the stand).
// A point passes when |K - 1| <= tolerance. The paper's grid: T = 3, 5, 7, 10 s and amplitudes
// 2, 5, 10 deg; its inclinometer gave K = 0.990..0.998.
//
// The faster variant runs one multisine per amplitude carrying all the periods at once on a
// common whole-cycle grid (duration a multiple of the periods' least common multiple); every
// period is then fitted in one least-squares solve.
#include <cstddef>
#include <vector>

#include "dsp/series.h"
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
  double residual_deg = 0.0;            // RMS residual of the device fit
  double thd = 0.0;                     // of the device output
  double amplitudeReference_deg = 0.0;  // fitted |X|
  double amplitudeDevice_deg = 0.0;     // fitted |Y|
  bool pass = false;
};

struct LinearityTable {
  double tolerance = 0.01;  // on |K - 1|
  std::vector<LinearityPoint> points;
  double gainMean = 0.0, gainStd = 0.0;  // sample std (n - 1) of K over the points
  bool pass = false;                     // every point passes
};

// One harmonic run. reference and device on one uniform grid (dsp::alignRecords).
// Throws rb::Error for mismatched records or too short a run.
LinearityPoint measureLinearity(const dsp::UniformSeries& reference,
                                const dsp::UniformSeries& device, double period_s,
                                double nominalAmplitude_deg, const SineFitOptions& options = {},
                                double tolerance = 0.01);

// One multisine run carrying all `periods_s`: one point per period. The span after settling (and
// before options.until_s) is cut to whole multiples of the common period. thd is 0: a period's
// harmonics fall on the other periods (2 x 1/10 Hz = 1/5 Hz), so a multisine cannot tell them
// apart.
std::vector<LinearityPoint> measureMultisineLinearity(const dsp::UniformSeries& reference,
                                                      const dsp::UniformSeries& device,
                                                      const std::vector<double>& periods_s,
                                                      double nominalAmplitude_deg,
                                                      const SineFitOptions& options = {},
                                                      double tolerance = 0.01);

// The steady part of a harmonic run whose RUN went at runStart_s (recording time): after the
// ramp in and settle_s more, whole periods up to the start of the ramp out. A fit over the ramps
// would weigh a lagging sensor's late envelope and bias K upwards. Throws rb::Error when not
// one whole period is left.
struct TimeSpan {
  double from_s = 0.0, to_s = 0.0;
};
TimeSpan steadySpan(const StandProgram& program, double runStart_s, double period_s,
                    double settle_s);

// Pass/fail of each point and of the table; mean and std of K.
LinearityTable makeLinearityTable(std::vector<LinearityPoint> points, double tolerance = 0.01);

// A harmonic run: amplitude_deg at 1/period_s for `cycles` whole cycles in the steady part
// between the ramps.
// Throws rb::Error when it exceeds the limits.
StandProgram makeHarmonicProgram(double period_s, double amplitude_deg, std::size_t cycles,
                                 double ramp_s, const StandLimits& limits);
// The multisine run of the fast variant: the periods at equal amplitudes, Schroeder phases,
// scaled so that its peak angle is peakAmplitude_deg, lasting `repeats` common periods plus
// the ramps. Throws rb::Error when the periods have no common period within 3600 s, or limits.
StandProgram makeLinearityMultisine(const std::vector<double>& periods_s, double peakAmplitude_deg,
                                    std::size_t repeats, double ramp_s, const StandLimits& limits);
// The least common multiple of periods given to 1 ms, in s.
double commonPeriod(const std::vector<double>& periods_s);

}  // namespace rb::program
