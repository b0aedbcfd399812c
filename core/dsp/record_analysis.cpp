#include "dsp/record_analysis.h"

namespace rb::dsp {

RecordAnalysis analyzeRecords(const TimedSeries& reference, const TimedSeries& device,
                              const AlignOptions& align, const AnalysisOptions& analysis) {
  RecordAnalysis out;
  out.aligned = alignRecords(reference, device, align);
  out.result = analyzeDynamicError(out.aligned.reference.value, out.aligned.device.value,
                                   out.aligned.reference.rate_hz, analysis,
                                   out.aligned.valid);
  return out;
}

}  // namespace rb::dsp
