// Speed of the dynamic-error engine against the FFTs it cannot avoid.
//   BM_Analyze          analyzeDynamicError() as the CLI calls it (plans, Welch checks, all).
//   BM_Correlations     Correlator (planned per call, as in the engine) + R_e.
//   BM_CorrelationsPlanned  the same with the Correlator made once, outside the loop.
//   BM_CorrelationPsd   the scipy_reference.py pipeline: centre, correlate, R_e, PSD, area.
//   BM_BareFfts         2 r2c + 3 c2r of the padded length + the DCT-I of the PSD grid,
//                       FFTW plans (FFTW_ESTIMATE, as in the engine) made outside the loop.
#include <benchmark/benchmark.h>
#include <fftw3.h>

#include <cmath>
#include <numeric>

#include "dsp/correlation.h"
#include "dsp/dynamic_error.h"
#include "dsp/spectrum.h"
#include "roll_signals.h"

namespace rb::bench {
namespace {

std::vector<double> centred(const std::vector<double>& v) {
  const double m = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i] - m;
  return out;
}

std::size_t maxLagFor(std::size_t n) {
  return dsp::chooseMaxLag(n, kSampleRate_hz, dsp::AnalysisOptions{}.lowestFrequency_hz);
}

void setSampleCounters(benchmark::State& state, std::size_t n) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.counters["M"] = static_cast<double>(maxLagFor(n));
}

// What scipy_reference.py does: centre, correlate, R_e, Blackman-Tukey PSD, its area.
double correlationPsdRms(const RollPair& p, std::size_t n) {
  dsp::Correlator correlator(n, maxLagFor(n));
  const auto re = correlator.correlate(centred(p.reference), centred(p.device)).errorCorrelation();
  const auto psd = dsp::blackmanTukeyPsd(re, kSampleRate_hz, dsp::LagWindow::TukeyHanning);
  return std::sqrt(dsp::totalArea(psd));
}

void BM_Analyze(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const RollPair p = makeRollPair(n, kSampleRate_hz);
  state.counters["sigma_deg"] =
      dsp::analyzeDynamicError(p.reference, p.device, kSampleRate_hz).errorRms_deg;
  for (auto _ : state) {
    const auto r = dsp::analyzeDynamicError(p.reference, p.device, kSampleRate_hz);
    benchmark::DoNotOptimize(r.errorRms_deg);
  }
  setSampleCounters(state, n);
}

void BM_Correlations(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const RollPair p = makeRollPair(n, kSampleRate_hz);
  const auto x0 = centred(p.reference), y0 = centred(p.device);
  for (auto _ : state) {
    dsp::Correlator correlator(n, maxLagFor(n));
    const auto re = correlator.correlate(x0, y0).errorCorrelation();
    benchmark::DoNotOptimize(re.data());
  }
  setSampleCounters(state, n);
}

// The same with one Correlator (FFTW plans and twiddles) kept across calls: the difference to
// BM_Correlations is the cost of planning per analysis.
void BM_CorrelationsPlanned(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const RollPair p = makeRollPair(n, kSampleRate_hz);
  const auto x0 = centred(p.reference), y0 = centred(p.device);
  dsp::Correlator correlator(n, maxLagFor(n));
  for (auto _ : state) {
    const auto re = correlator.correlate(x0, y0).errorCorrelation();
    benchmark::DoNotOptimize(re.data());
  }
  setSampleCounters(state, n);
}

void BM_CorrelationPsd(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const RollPair p = makeRollPair(n, kSampleRate_hz);
  state.counters["sigma_deg"] = correlationPsdRms(p, n);
  for (auto _ : state) benchmark::DoNotOptimize(correlationPsdRms(p, n));
  setSampleCounters(state, n);
}

// FFTW buffers and plans of one analysis size; the plans are what the engine makes.
struct BareTransforms {
  explicit BareTransforms(std::size_t n, std::size_t maxLag)
      : length(dsp::Correlator(n, maxLag).fftLength()), dctPoints(2 * maxLag + 1) {
    const int len = static_cast<int>(length);
    x = fftw_alloc_real(length);
    y = fftw_alloc_real(length);
    out = fftw_alloc_real(length);
    fx = fftw_alloc_complex(length / 2 + 1);
    fy = fftw_alloc_complex(length / 2 + 1);
    dctIn = fftw_alloc_real(dctPoints);
    dctOut = fftw_alloc_real(dctPoints);
    forward = fftw_plan_dft_r2c_1d(len, x, fx, FFTW_ESTIMATE);
    inverse = fftw_plan_dft_c2r_1d(len, fx, out, FFTW_ESTIMATE | FFTW_DESTROY_INPUT);
    dct = fftw_plan_r2r_1d(static_cast<int>(dctPoints), dctIn, dctOut, FFTW_REDFT00, FFTW_ESTIMATE);
  }
  ~BareTransforms() {
    for (auto* p : {forward, inverse, dct}) fftw_destroy_plan(p);
    for (auto* p : {x, y, out, dctIn, dctOut}) fftw_free(p);
    for (auto* p : {fx, fy}) fftw_free(p);
  }
  BareTransforms(const BareTransforms&) = delete;
  BareTransforms& operator=(const BareTransforms&) = delete;

  // c2r destroys its input; the third inverse reuses a destroyed (finite) spectrum, which
  // costs the same because FFTW's work does not depend on the values.
  void run() {
    fftw_execute_dft_r2c(forward, x, fx);
    fftw_execute_dft_r2c(forward, y, fy);
    fftw_execute_dft_c2r(inverse, fx, out);
    fftw_execute_dft_c2r(inverse, fy, out);
    fftw_execute_dft_c2r(inverse, fx, out);
    fftw_execute(dct);
  }

  std::size_t length, dctPoints;
  double *x, *y, *out, *dctIn, *dctOut;
  fftw_complex *fx, *fy;
  fftw_plan forward, inverse, dct;
};

void BM_BareFfts(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const RollPair p = makeRollPair(n, kSampleRate_hz);
  BareTransforms t(n, maxLagFor(n));
  std::fill(t.x, t.x + t.length, 0.0);
  std::fill(t.y, t.y + t.length, 0.0);
  std::copy(p.reference.begin(), p.reference.end(), t.x);
  std::copy(p.device.begin(), p.device.end(), t.y);
  std::fill(t.dctIn, t.dctIn + t.dctPoints, 1.0);
  for (auto _ : state) {
    t.run();
    benchmark::DoNotOptimize(t.out[0]);
    benchmark::DoNotOptimize(t.dctOut[0]);
  }
  setSampleCounters(state, n);
  state.counters["fft_length"] = static_cast<double>(t.length);
}

constexpr auto kShort = static_cast<std::int64_t>(kShortRecord);
constexpr auto kLong = static_cast<std::int64_t>(kLongRecord);

BENCHMARK(BM_Analyze)->Arg(kShort)->Arg(kLong)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Correlations)->Arg(kShort)->Arg(kLong)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CorrelationsPlanned)->Arg(kShort)->Arg(kLong)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CorrelationPsd)->Arg(kShort)->Arg(kLong)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareFfts)->Arg(kShort)->Arg(kLong)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rb::bench
