#include "program/waveform_program.h"

#include <algorithm>
#include <cmath>

#include "dsp/error.h"
#include "dsp/fft.h"
#include "dsp/resample.h"
#include "dsp/statistics.h"
#include "program/record_spectrum.h"
#include "program/synthesis.h"
#include "program/synthesis_internal.h"

namespace rb::program {
namespace {

void validate(const dsp::TimedSeries& r, const StandLimits& limits, const WaveformOptions& o) {
  validateLimits(limits);
  if (r.size() < 16 || r.time_s.size() != r.size())
    throw Error("makeWaveformProgram(): the record has fewer than 16 samples");
  for (std::size_t i = 1; i < r.size(); ++i)
    if (!(r.time_s[i] > r.time_s[i - 1]) || !std::isfinite(r.value[i]))
      throw Error("makeWaveformProgram(): bad time or angle at sample " + std::to_string(i));
  if (!(o.rate_hz > 2.0 * limits.maxFrequency_hz))
    throw Error("makeWaveformProgram(): the rate must exceed twice the stand's highest frequency");
  if (o.bands < 1) throw Error("makeWaveformProgram(): need at least one comparison band");
  if (!(o.ramp_s >= 0.0)) throw Error("makeWaveformProgram(): the ramp must not be negative");
}

// Zero every FFT bin outside [lo, hi] Hz.
void bandLimit(std::vector<double>& x, double rate, double lo, double hi) {
  const std::size_t n = x.size();
  dsp::RealFft fft(n);
  std::vector<dsp::Complex> spectrum;
  fft.forward(x, spectrum);
  for (std::size_t m = 0; m < spectrum.size(); ++m) {
    const double f = static_cast<double>(m) * rate / static_cast<double>(n);
    if (f < lo || f > hi) spectrum[m] = 0.0;
  }
  fft.inverse(spectrum, x);
  for (auto& v : x) v /= static_cast<double>(n);
}

double bandErrorDbMax(const dsp::UniformSeries& record, const dsp::UniformSeries& program,
                      const StandLimits& limits, std::size_t bands) {
  const auto a = analyzeRecordSpectrum(record).psd, b = analyzeRecordSpectrum(program).psd;
  const dsp::Band band = varianceBand(a, 0.99);
  const double lo = std::max(band.low_hz, limits.minFrequency_hz);
  const double hi = std::min(band.high_hz, limits.maxFrequency_hz);
  double worst = 0.0;
  for (std::size_t g = 0; g < bands && hi > lo; ++g) {
    const dsp::Band part{lo + (hi - lo) * static_cast<double>(g) / static_cast<double>(bands),
                         lo + (hi - lo) * static_cast<double>(g + 1) / static_cast<double>(bands)};
    const double target = dsp::bandArea(a, part), made = dsp::bandArea(b, part);
    if (target > 0.0 && made > 0.0)
      worst = std::max(worst, std::abs(10.0 * std::log10(made / target)));
  }
  return worst;
}

}  // namespace

StandProgram makeWaveformProgram(const dsp::TimedSeries& record, const StandLimits& limits,
                                 const WaveformOptions& o) {
  validate(record, limits, o);
  const double span = record.time_s.back() - record.time_s.front();
  const double duration = std::min(span, o.duration_s.value_or(span));
  if (!(duration > 2.0 * o.ramp_s))
    throw Error("makeWaveformProgram(): the record is shorter than its ramps");
  const auto count = static_cast<std::size_t>(std::floor(duration * o.rate_hz + 1e-9)) + 1;
  std::vector<double> x = dsp::interpolateLinear(record, record.time_s.front(), o.rate_hz, count);
  const double mu = dsp::mean(x);
  for (auto& v : x) v -= mu;
  const double recordNyquist = 0.5 * dsp::medianRate(record);
  bandLimit(x, o.rate_hz, limits.minFrequency_hz, std::min(limits.maxFrequency_hz, recordNyquist));
  StandProgram p;
  p.waveform = Waveform{o.rate_hz, x};
  p.duration_s = static_cast<double>(count - 1) / o.rate_hz;
  p.ramp_s = o.ramp_s;
  p.limits = limits;
  fitWithinLimits(p, limits, {true, 1e9, o.limitMargin});
  const SampledMotion motion = sampleMotion(p, o.rate_hz);
  const MotionPeaks peaks = programPeaks(p);
  p.fidelity.peakAngle_deg = peaks.angle_deg;
  p.fidelity.peakRate_dps = peaks.rate_dps;
  p.fidelity.peakAcc_dps2 = peaks.acc_dps2;
  const double rms = std::sqrt(dsp::variance(p.waveform->angle_deg));
  p.fidelity.crestFactor = rms > 0.0 ? peaks.angle_deg / rms : 0.0;
  const dsp::UniformSeries original{
      0.0, o.rate_hz, dsp::interpolateLinear(record, record.time_s.front(), o.rate_hz, count)};
  p.fidelity.bandErrorDbMax =
      bandErrorDbMax(original, {0.0, o.rate_hz, motion.angle_deg}, limits, o.bands);
  p.description = detail::formatText("waveform: %zu samples at %.4g Hz", count, o.rate_hz);
  return p;
}

}  // namespace rb::program
