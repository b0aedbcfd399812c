#include "demo/demo_linearity.h"

#include "dsp/resample.h"

namespace rb::cli {
namespace {

constexpr std::size_t kCycles = 6;  // one to settle, five fitted

dsp::TimedSeries window(const std::vector<double>& t, const std::vector<double>& v, double from,
                        double to) {
  dsp::TimedSeries s;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from || t[i] > to) continue;
    s.time_s.push_back(t[i]);
    s.value.push_back(v[i]);
  }
  return s;
}

}  // namespace

program::StandProgram linearityProgram(double period_s, double amplitude_deg,
                                       const program::StandLimits& limits) {
  return program::makeHarmonicProgram(period_s, amplitude_deg, kCycles, period_s, limits);
}

program::LinearityPoint fitLinearityRun(const RecordedRun& run,
                                        const program::StandProgram& program, double period_s,
                                        double amplitude_deg, double tolerance) {
  // Whole cycles of the steady part: after the ramp in and one settling cycle, before the ramp out.
  const double from = run.runStart_s + program.ramp_s + period_s;
  const double to = run.runStart_s + program.duration_s - program.ramp_s;
  const auto [rt, rv] = referenceColumns(run);
  const auto [dt, dv] = deviceColumns(run);
  const auto aligned = dsp::alignRecords(window(rt, rv, from, to), window(dt, dv, from, to));
  return program::measureLinearity(aligned.reference, aligned.device, period_s, amplitude_deg, {},
                                   tolerance);
}

}  // namespace rb::cli
