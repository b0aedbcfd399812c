#pragma once
// Stage 2 of the quick plan: the target's multisine on the grid of a program period T
// (dynamicPeriod_s), repeated up to kMaxDynamicPeriods times in one program, and an adaptive stop
// on U(sigma) at whole periods. The stand cannot be told to end its program early at a period
// boundary with a planned ramp out, so the demo watches the live run: once both streams have
// passed the end of the k-th whole period after the ramp in, it analyses those k periods (as the
// session's analysis will: dsp::analyzeRecords, the same options) and, when U <= tolerance x
// sigma, ends the program there as planned (TestLifecycle::endRunEarly): the stand stops under
// control with the recorder's stop ramp, as for any stop, and escalates to ESTOP as for any stop;
// the run is "completed" only when it came to rest without escalation, with the stop's reason as
// its status detail in the session. Its analysis is cut at those k whole periods
// (DynamicParameters::steadyUntil_s), never over the stop's ramp down. A run that never meets
// the criterion ends with its program.
#include <optional>

#include "demo/demo_recording.h"
#include "demo/demo_scenario.h"
#include "dsp/dynamic_error.h"
#include "program/synthesis.h"

namespace rb::cli {

// The target's multisine whose harmonics lie on the grid of period_s, lasting `periods` whole
// periods plus the ramps (the motion repeats with period_s).
program::SynthesisResult repeatedProgram(const program::RecordSpectrum& target,
                                         const program::StandLimits& limits, double period_s,
                                         std::size_t periods);

class PeriodBoundaryStop {
 public:
  PeriodBoundaryStop(const program::StandProgram& program, double period_s, std::size_t periods,
                     dsp::AnalysisOptions analysis, double tolerance, DemoLog log);
  // A RunWatcher: the stop's reason at the first period boundary where U <= tolerance x sigma.
  std::optional<QString> operator()(const RecordedRun& live);
  // The whole periods analysed when it stopped the run; 0 while it has not.
  std::size_t stoppedAfter() const { return stoppedAfter_; }

 private:
  double ramp_s_, period_s_;
  std::size_t periods_, next_ = 1, stoppedAfter_ = 0;
  dsp::AnalysisOptions analysis_;
  double tolerance_;
  DemoLog log_;
};

}  // namespace rb::cli
