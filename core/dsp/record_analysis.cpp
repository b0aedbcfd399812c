#include "dsp/record_analysis.h"

#include "dsp/uncertainty.h"

namespace rb::dsp {

RecordAnalysis analyzeRecords(const TimedSeries& reference, const TimedSeries& device,
                              const AlignOptions& align, const AnalysisOptions& analysis) {
  RecordAnalysis out;
  out.aligned = alignRecords(reference, device, align);
  out.result = analyzeDynamicError(out.aligned.reference.value, out.aligned.device.value,
                                   out.aligned.reference.rate_hz, analysis,
                                   out.aligned.valid);
  // The budget again with what only the records know: their own resolution and the
  // interpolator's passband.
  const UncertaintyInputs inputs{analysis.referenceUncertainty_deg, analysis.timeUncertainty_s,
                                 out.aligned.interpolationPassbandHz,
                                 quantisationStep(reference.value), quantisationStep(device.value),
                                 analysis.targetReproduction};
  out.result.uncertainty = makeBudget(out.result, inputs, analysis.confidence);
  return out;
}

}  // namespace rb::dsp
