#pragma once
// The dynamic-error result as JSON, with the keys that `rollbench-cli analyze --json`
// promises (scripts and QA depend on them) and that sessions store.
#include <QJsonArray>
#include <QJsonObject>
#include <span>

#include "dsp/dynamic_error.h"

namespace rb::json {

QJsonArray toArray(std::span<const double> values);
QJsonObject spectrumToJson(const dsp::Spectrum& spectrum);

// All result keys; the PSD under "psd"; optionally the correlation and transfer detail.
QJsonObject analysisToJson(const dsp::AnalysisResult& result, bool withDetail = false);
QJsonObject optionsToJson(const dsp::AnalysisOptions& options);
dsp::AnalysisOptions optionsFromJson(const QJsonObject& json);

}  // namespace rb::json
