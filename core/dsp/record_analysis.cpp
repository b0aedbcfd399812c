#include "dsp/record_analysis.h"

#include <future>

#include "dsp/uncertainty.h"

namespace rb::dsp {

namespace {

bool insideRest(const std::vector<RestSpan>& spans, double t) {
  for (const auto& s : spans)
    if (t >= s.begin_s && t <= s.to_s) return true;
  return false;
}

// The mean of e over the grid's valid pairs outside the rest spans (after the static
// calibration, as the bias is), nullopt when the stand never moved.
std::optional<double> meanErrorInMotion(const AlignedPair& a, const std::vector<RestSpan>& spans,
                                        const AnalysisOptions& analysis) {
  const auto [offset, scale] = analysis.calibration.value_or(StaticCalibration{});
  const auto& x = a.reference;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!a.valid.empty() && a.valid[k] == 0) continue;
    if (insideRest(spans, x.start_s + static_cast<double>(k) / x.rate_hz)) continue;
    sum += (a.device.value[k] - offset) / scale - x.value[k];
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / static_cast<double>(n);
}

// referenceStep, deviceStep : the raw records' resolutions (quantisationStep), taken before
// they may be freed.
// rest: the static offset; restInside: it was measured in these records, so their rest spans are
// left out of the mean error in motion.
void analyzeAligned(RecordAnalysis& out, const AnalysisOptions& analysis, double referenceStep,
                    double deviceStep, const std::optional<StaticOffset>& rest, bool restInside) {
  // The budget with what only the records know: their own resolutions and the interpolator's
  // passband.
  const RecordInputs records{out.aligned.interpolationPassbandHz, referenceStep, deviceStep};
  out.result =
      analyzeDynamicError(out.aligned.reference.value, out.aligned.device.value,
                          out.aligned.reference.rate_hz, analysis, out.aligned.valid, records);
  if (rest) {
    applyStaticOffset(
        out.result, *rest,
        restInside ? meanErrorInMotion(out.aligned, rest->spans, analysis) : std::nullopt);
  } else {
    setTotalError(out.result);
  }
}

}  // namespace

std::optional<StaticOffset> restOffsetOf(const TimedSeries& reference, const TimedSeries& device,
                                         const AnalysisOptions& analysis) {
  if (!analysis.calibration) return measureStaticOffset(reference, device);
  TimedSeries calibrated = device;
  const auto [offset, scale] = *analysis.calibration;
  for (double& v : calibrated.value) v = (v - offset) / scale;
  return measureStaticOffset(reference, calibrated);
}

namespace {

// What analyzeAligned needs of the raw records besides their alignment: their resolutions and,
// without a given one, the rest offset inside them.
struct RecordFacts {
  double referenceStep = 0.0, deviceStep = 0.0;
  std::optional<StaticOffset> rest;
};

// The facts on a second thread while this one aligns the records (read-only on both, so the
// result does not depend on the scheduling).
RecordAnalysis alignBeside(const TimedSeries& reference, const TimedSeries& device,
                           const AlignOptions& align, const AnalysisOptions& analysis,
                           bool restInside, RecordFacts& facts) {
  auto beside = std::async(std::launch::async, [&] {
    RecordFacts f;
    if (restInside) f.rest = restOffsetOf(reference, device, analysis);
    f.referenceStep = quantisationStep(reference.value);
    f.deviceStep = quantisationStep(device.value);
    return f;
  });
  RecordAnalysis out;
  out.aligned = alignRecords(reference, device, align);  // on a throw, ~future waits for beside
  const RecordFacts f = beside.get();
  facts.referenceStep = f.referenceStep;
  facts.deviceStep = f.deviceStep;
  if (restInside) facts.rest = f.rest;
  return out;
}

}  // namespace

RecordAnalysis analyzeRecords(const TimedSeries& reference, const TimedSeries& device,
                              const AlignOptions& align, const AnalysisOptions& analysis,
                              std::optional<StaticOffset> rest) {
  const bool restInside = !rest;
  RecordFacts facts{0.0, 0.0, rest};
  RecordAnalysis out = alignBeside(reference, device, align, analysis, restInside, facts);
  analyzeAligned(out, analysis, facts.referenceStep, facts.deviceStep, facts.rest, restInside);
  return out;
}

RecordAnalysis analyzeRecords(TimedSeries&& reference, TimedSeries&& device,
                              const AlignOptions& align, const AnalysisOptions& analysis,
                              std::optional<StaticOffset> rest) {
  const bool restInside = !rest;
  RecordFacts facts{0.0, 0.0, rest};
  RecordAnalysis out = alignBeside(reference, device, align, analysis, restInside, facts);
  reference = {};
  device = {};
  analyzeAligned(out, analysis, facts.referenceStep, facts.deviceStep, facts.rest, restInside);
  return out;
}

}  // namespace rb::dsp
