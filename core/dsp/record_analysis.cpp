#include "dsp/record_analysis.h"

#include "dsp/uncertainty.h"

namespace rb::dsp {

namespace {

// referenceStep, deviceStep : the raw records' resolutions (quantisationStep), taken before
// they may be freed.
void analyzeAligned(RecordAnalysis& out, const AnalysisOptions& analysis, double referenceStep,
                    double deviceStep) {
  out.result = analyzeDynamicError(out.aligned.reference.value, out.aligned.device.value,
                                   out.aligned.reference.rate_hz, analysis, out.aligned.valid);
  // The budget again with what only the records know: their own resolution and the
  // interpolator's passband.
  const UncertaintyInputs inputs{analysis.referenceUncertainty_deg,
                                 analysis.timeUncertainty_s,
                                 out.aligned.interpolationPassbandHz,
                                 referenceStep,
                                 deviceStep,
                                 analysis.targetReproduction};
  out.result.uncertainty = makeBudget(out.result, inputs, analysis.confidence);
}

}  // namespace

RecordAnalysis analyzeRecords(const TimedSeries& reference, const TimedSeries& device,
                              const AlignOptions& align, const AnalysisOptions& analysis) {
  RecordAnalysis out;
  out.aligned = alignRecords(reference, device, align);
  analyzeAligned(out, analysis, quantisationStep(reference.value), quantisationStep(device.value));
  return out;
}

RecordAnalysis analyzeRecords(TimedSeries&& reference, TimedSeries&& device,
                              const AlignOptions& align, const AnalysisOptions& analysis) {
  RecordAnalysis out;
  out.aligned = alignRecords(reference, device, align);
  const double referenceStep = quantisationStep(reference.value);
  const double deviceStep = quantisationStep(device.value);
  reference = {};
  device = {};
  analyzeAligned(out, analysis, referenceStep, deviceStep);
  return out;
}

}  // namespace rb::dsp
