#pragma once
// Stage 1 of the demo: harmonic runs on the paper's grid and their least-squares sine fits (the
// paper plan), or one multisine run per amplitude level carrying all the grid's periods (the
// quick plan, program/linearity.h).
#include "demo/demo_recording.h"
#include "program/linearity.h"

namespace rb::cli {

struct LinearityRun {
  program::StandProgram program;
  RecordedRun recording;
  std::vector<program::LinearityPoint> points;  // one (harmonic) or one per tone (multisine)
};

// The program of one grid point: whole cycles after a settling cycle, ramps of one period.
program::StandProgram linearityProgram(double period_s, double amplitude_deg,
                                       const program::StandLimits& limits);

// K, phase and residual of a recorded harmonic run: the fit skips the ramp in and one settling
// cycle, and stops at the ramp out.
program::LinearityPoint fitLinearityRun(const RecordedRun& run,
                                        const program::StandProgram& program, double period_s,
                                        double amplitude_deg, double tolerance);

// The quick plan's multisine runs: the grid's periods on a 70 s common period (3.043, 5.385, 7,
// 10 s), one common period fitted after kMultisineSettle_s, ramps of kMultisineRamp_s; a third of
// the 210 s that the periods' least common multiple would take.
inline constexpr double kMultisineCommonPeriod_s = 70.0;
inline constexpr double kMultisineRamp_s = 5.0;
inline constexpr double kMultisineSettle_s = 2.0;

// The multisine of one amplitude level: its peak angle is peak_deg.
program::StandProgram multisineLinearityProgram(const std::vector<double>& periods_s,
                                                double peak_deg,
                                                const program::StandLimits& limits);

// One point per tone of a recorded multisine run, each labelled with its tone's own amplitude.
std::vector<program::LinearityPoint> fitMultisineRun(const RecordedRun& run,
                                                     const program::StandProgram& program,
                                                     const std::vector<double>& periods_s,
                                                     double tolerance);

}  // namespace rb::cli
