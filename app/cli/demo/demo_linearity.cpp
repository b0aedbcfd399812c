#include "demo/demo_linearity.h"

#include "dsp/resample.h"

namespace rb::cli {
namespace {

constexpr std::size_t kCycles = 6;  // one to settle, five fitted

}  // namespace

program::StandProgram linearityProgram(double period_s, double amplitude_deg,
                                       const program::StandLimits& limits) {
  return program::makeHarmonicProgram(period_s, amplitude_deg, kCycles, period_s, limits);
}

program::LinearityPoint fitLinearityRun(const RecordedRun& run,
                                        const program::StandProgram& program, double period_s,
                                        double amplitude_deg, double tolerance) {
  // Whole cycles of the steady part: after the ramp in and one settling cycle, before the ramp out.
  const auto span = program::steadySpan(program, run.runStart_s, period_s, period_s);
  const auto [rt, rv] = referenceColumns(run);
  const auto [dt, dv] = deviceColumns(run);
  const auto aligned = dsp::alignRecords(dsp::timeWindow({rt, rv}, span.from_s, span.to_s),
                                         dsp::timeWindow({dt, dv}, span.from_s, span.to_s));
  return program::measureLinearity(aligned.reference, aligned.device, period_s, amplitude_deg, {},
                                   tolerance);
}

}  // namespace rb::cli
