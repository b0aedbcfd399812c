#include "dsp/record_analysis.h"

namespace rb::dsp {

namespace {

void analyzeAligned(RecordAnalysis& out, const AnalysisOptions& analysis) {
  out.result = analyzeDynamicError(out.aligned.reference.value, out.aligned.device.value,
                                   out.aligned.reference.rate_hz, analysis,
                                   out.aligned.valid);
}

}  // namespace

RecordAnalysis analyzeRecords(const TimedSeries& reference, const TimedSeries& device,
                              const AlignOptions& align, const AnalysisOptions& analysis) {
  RecordAnalysis out;
  out.aligned = alignRecords(reference, device, align);
  analyzeAligned(out, analysis);
  return out;
}

RecordAnalysis analyzeRecords(TimedSeries&& reference, TimedSeries&& device,
                              const AlignOptions& align, const AnalysisOptions& analysis) {
  RecordAnalysis out;
  out.aligned = alignRecords(reference, device, align);
  reference = {};
  device = {};
  analyzeAligned(out, analysis);
  return out;
}

}  // namespace rb::dsp
