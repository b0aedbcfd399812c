// Speed of program synthesis (issue 3 target: synthesis + prediction, 60 harmonics over 15 min,
// under 50 ms).
//   BM_SynthesisMinimumCrest  synthesizeProgram() with Schroeder + 200 clipping passes (default),
//                             the limit check and the prediction report.
//   BM_SynthesisRandomPhases  the same with seeded random phases (no clipping unless a limit
//   binds). BM_Prediction             predictProgram() alone on the synthesised program.
#include <benchmark/benchmark.h>

#include "program/roll_response.h"
#include "program/synthesis.h"

namespace {

using namespace rb::program;

rb::dsp::Spectrum target() {
  const SeaSpectrum sea({SeaModel::Jonswap, 3.0, 10.0, 3.3});
  return rollSpectrum(sea, {12.0, 0.08, 1.0}, 1.0, 0.0005);
}

SynthesisOptions options(PhaseMethod phases) {
  SynthesisOptions o;
  o.harmonics = 60;
  o.duration_s = 900.0;
  o.phases = phases;
  return o;
}

void BM_SynthesisMinimumCrest(benchmark::State& state) {
  const auto t = target();
  const auto o = options(PhaseMethod::MinimumCrest);
  for (auto _ : state) benchmark::DoNotOptimize(synthesizeProgram(t, {}, o));
}
BENCHMARK(BM_SynthesisMinimumCrest)->Unit(benchmark::kMillisecond);

void BM_SynthesisRandomPhases(benchmark::State& state) {
  const auto t = target();
  const auto o = options(PhaseMethod::Random);
  for (auto _ : state) benchmark::DoNotOptimize(synthesizeProgram(t, {}, o));
}
BENCHMARK(BM_SynthesisRandomPhases)->Unit(benchmark::kMillisecond);

void BM_Prediction(benchmark::State& state) {
  const auto t = target();
  const auto r = synthesizeProgram(t, {}, options(PhaseMethod::MinimumCrest));
  for (auto _ : state) benchmark::DoNotOptimize(predictProgram(r.program, t, r.bandEdges_hz));
}
BENCHMARK(BM_Prediction)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
