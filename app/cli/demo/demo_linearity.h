#pragma once
// Stage 1 of the demo: harmonic runs on the paper's grid and their least-squares sine fits.
#include "demo/demo_recording.h"
#include "program/linearity.h"

namespace rb::cli {

struct LinearityRun {
  program::StandProgram program;
  RecordedRun recording;
  program::LinearityPoint point;
};

// The program of one grid point: whole cycles after a settling cycle, ramps of one period.
program::StandProgram linearityProgram(double period_s, double amplitude_deg,
                                       const program::StandLimits& limits);

// K, phase and residual of a recorded harmonic run: the fit skips the ramp in and one settling
// cycle, and stops at the ramp out.
program::LinearityPoint fitLinearityRun(const RecordedRun& run,
                                        const program::StandProgram& program, double period_s,
                                        double amplitude_deg, double tolerance);

}  // namespace rb::cli
