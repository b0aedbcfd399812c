#pragma once
// The dynamic-error result as JSON, with the keys that `rollbench-cli analyze --json`
// promises (scripts and QA depend on them) and that sessions store.
#include <QJsonArray>
#include <QJsonObject>
#include <span>

#include "dsp/dynamic_error.h"
#include "json/json_text.h"

namespace rb::json {

QJsonArray toArray(std::span<const double> values);
QJsonObject spectrumToJson(const dsp::Spectrum& spectrum);

// All result keys; the PSD under "psd"; optionally the correlation and transfer detail.
QJsonObject analysisToJson(const dsp::AnalysisResult& result, bool withDetail = false);
// The same in two parts for fast writers (rollbench-cli analyze --json): the object without its
// arrays, and the arrays as compact JSON text (json_text.h), "psd" only when withPsd.
// compactTextWith(analysisScalarsToJson(r), analysisArraysText(r, true, d)) reads back as
// analysisToJson(r, d).
QJsonObject analysisScalarsToJson(const dsp::AnalysisResult& result);
std::vector<RawMember> analysisArraysText(const dsp::AnalysisResult& result, bool withPsd,
                                          bool withDetail);
QJsonObject optionsToJson(const dsp::AnalysisOptions& options);
dsp::AnalysisOptions optionsFromJson(const QJsonObject& json);

}  // namespace rb::json
