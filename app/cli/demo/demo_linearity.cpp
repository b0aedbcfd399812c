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

program::StandProgram multisineLinearityProgram(const std::vector<double>& periods_s,
                                                double peak_deg,
                                                const program::StandLimits& limits) {
  auto p = program::makeLinearityMultisine(periods_s, peak_deg, 1, kMultisineRamp_s, limits,
                                           kMultisineCommonPeriod_s);
  // The settling time before the fitted common period, and a second after it so that the aligned
  // grid surely holds the whole period: the motion is periodic, so the steady part grows by them
  // and its peaks stay those checked.
  p.duration_s += kMultisineSettle_s + 1.0;
  return p;
}

std::vector<program::LinearityPoint> fitMultisineRun(const RecordedRun& run,
                                                     const program::StandProgram& program,
                                                     const std::vector<double>& periods_s,
                                                     double tolerance) {
  const double from = run.runStart_s + program.ramp_s + kMultisineSettle_s;
  const double to = run.runStart_s + program.duration_s - program.ramp_s;
  const auto [rt, rv] = referenceColumns(run);
  const auto [dt, dv] = deviceColumns(run);
  const auto aligned =
      dsp::alignRecords(dsp::timeWindow({rt, rv}, from, to), dsp::timeWindow({dt, dv}, from, to));
  std::vector<double> amplitudes;  // the program's harmonics are in the order of periods_s
  for (const auto& h : program.harmonics) amplitudes.push_back(h.amplitude_deg);
  return program::measureMultisineLinearity(aligned.reference, aligned.device, periods_s,
                                            amplitudes, {}, tolerance, kMultisineCommonPeriod_s);
}

}  // namespace rb::cli
