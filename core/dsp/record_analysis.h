#pragma once
// The whole path from two timestamped records to the dynamic-error result: align them on one
// grid (resample.h), then analyse (dynamic_error.h). The CLI, the GUI and session re-analysis
// all go through here so that they give identical numbers.
#include "dsp/dynamic_error.h"
#include "dsp/resample.h"

namespace rb::dsp {

struct RecordAnalysis {
  AlignedPair aligned;
  AnalysisResult result;
};

RecordAnalysis analyzeRecords(const TimedSeries& reference, const TimedSeries& device,
                              const AlignOptions& align = {}, const AnalysisOptions& analysis = {});
// The same, taking the records over: they are freed once aligned, before the analysis allocates
// its buffers (a 15-min pair at 1 kHz: 29 MB less at the peak, and that memory reused).
RecordAnalysis analyzeRecords(TimedSeries&& reference, TimedSeries&& device,
                              const AlignOptions& align = {}, const AnalysisOptions& analysis = {});

}  // namespace rb::dsp
