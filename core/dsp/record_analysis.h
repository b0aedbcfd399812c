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

// rest: the device's static offset measured outside these records (a session's rest before its
// run); without one, rest spans inside the records give it (static_offset.h), if they hold any.
RecordAnalysis analyzeRecords(const TimedSeries& reference, const TimedSeries& device,
                              const AlignOptions& align = {}, const AnalysisOptions& analysis = {},
                              std::optional<StaticOffset> rest = std::nullopt);
// The same, taking the records over: they are freed once aligned, before the analysis allocates
// its buffers (a 15-min pair at 1 kHz: 29 MB less at the peak, and that memory reused).
RecordAnalysis analyzeRecords(TimedSeries&& reference, TimedSeries&& device,
                              const AlignOptions& align = {}, const AnalysisOptions& analysis = {},
                              std::optional<StaticOffset> rest = std::nullopt);

// The static offset of the device at rest in these records, after the analysis's static
// calibration if it has one.
std::optional<StaticOffset> restOffsetOf(const TimedSeries& reference, const TimedSeries& device,
                                         const AnalysisOptions& analysis);

}  // namespace rb::dsp
