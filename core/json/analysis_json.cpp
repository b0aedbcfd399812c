#include "json/analysis_json.h"

#include "json/uncertainty_json.h"

namespace rb::json {

QJsonArray toArray(std::span<const double> values) {
  QJsonArray a;
  for (double v : values) a.append(v);
  return a;
}

QJsonObject spectrumToJson(const dsp::Spectrum& s) {
  return {{"frequency_hz", toArray(s.frequency_hz)}, {"density_deg2_per_hz", toArray(s.density)}};
}

namespace {

QJsonObject diagnosticsToJson(const dsp::Diagnostics& d) {
  QJsonArray flags, peaks;
  for (const auto& f : d.flags) flags.append(QString::fromStdString(f));
  for (const auto& p : d.peaks)
    peaks.append(QJsonObject{{"frequency_hz", p.frequency_hz}, {"share", p.share}});
  return {{"drift_share", d.driftShare},
          {"hf_noise_share", d.hfNoiseShare},
          {"flags", flags},
          {"peaks", peaks}};
}

QJsonObject transferToJson(const dsp::TransferEstimate& t) {
  return {{"frequency_hz", toArray(t.frequency_hz)},
          {"gain", toArray(t.gain)},
          {"phase_rad", toArray(t.phase_rad)},
          {"coherence", toArray(t.coherence)}};
}

QJsonArray bandToJson(const dsp::Band& b) {
  return {b.low_hz, b.high_hz};
}

}  // namespace

QJsonObject analysisScalarsToJson(const dsp::AnalysisResult& r) {
  QJsonObject o{
      {"samples", static_cast<qint64>(r.samples)},
      {"sample_rate_hz", r.sampleRate_hz},
      {"duration_s", r.duration_s},
      {"bias_deg", r.bias_deg},
      {"error_variance_deg2", r.errorVariance_deg2},
      {"error_rms_deg", r.errorRms_deg},
      {"error_rms_ci95_deg", QJsonArray{r.ciLow_deg, r.ciHigh_deg}},
      {"degrees_of_freedom", r.degreesOfFreedom},
      {"variance_of_variance_deg4", r.varianceOfVariance_deg4},
      {"coherent_variance_deg2", r.coherentVariance_deg2},
      {"residual_variance_deg2", r.residualVariance_deg2},
      {"residual_dof", r.residualDof},
      {"bias_uncertainty_deg", r.biasUncertainty_deg},
      {"dynamic_bias_deg", r.dynamicBias_deg},
      {"dynamic_bias_uncertainty_deg", r.dynamicBiasUncertainty_deg},
      {"total_error_deg", r.totalError_deg},
      {"total_error_uncertainty_deg", r.totalErrorUncertainty_deg},
      {"grid_samples", static_cast<qint64>(r.gridSamples)},
      {"uncertainty", budgetToJson(r.uncertainty)},
      {"sample_rms_deg", r.sampleRms_deg},
      {"welch_rms_deg", r.welchRms_deg},
      {"latency_s", r.latency_s},
      {"motion_correlated_share", r.motionShare},
      {"motion_correlated_variance_deg2", r.motionVariance_deg2},
      {"noise_variance_deg2", r.noiseVariance_deg2},
      {"max_lag_s", r.maxLag_s},
      {"max_lag_samples", static_cast<qint64>(r.maxLag)},
      {"window", QString::fromStdString(dsp::lagWindowName(r.window))},
      {"diagnostics", diagnosticsToJson(r.diagnostics)},
  };
  if (r.staticOffset)
    o["static_offset"] = QJsonObject{{"offset_deg", r.staticOffset->offset_deg},
                                     {"uncertainty_deg", r.staticOffset->uncertainty_deg},
                                     {"rest_s", r.staticOffset->duration_s},
                                     {"samples", static_cast<qint64>(r.staticOffset->samples)}};
  if (r.band) {
    o["band_hz"] = bandToJson(*r.band);
    o["band_rms_deg"] = r.bandRms_deg;
    o["band_variance_deg2"] = r.bandVariance_deg2;
    o["share_below_band"] = r.shareBelowBand;
    o["share_above_band"] = r.shareAboveBand;
  }
  return o;
}

QJsonObject analysisToJson(const dsp::AnalysisResult& r, bool withDetail) {
  QJsonObject o = analysisScalarsToJson(r);
  o["psd"] = spectrumToJson(r.psd);
  if (withDetail) {
    o["welch_psd"] = spectrumToJson(r.welchPsd);
    o["transfer"] = transferToJson(r.transfer);
    o["error_correlation_deg2"] = toArray(r.errorCorrelation);
  }
  return o;
}

std::vector<RawMember> analysisArraysText(const dsp::AnalysisResult& r, bool withPsd,
                                          bool withDetail) {
  const auto spectrum = [](const dsp::Spectrum& s) {
    return numberColumnsText(
        {{"frequency_hz", s.frequency_hz}, {"density_deg2_per_hz", s.density}});
  };
  std::vector<RawMember> members;
  if (withPsd) members.emplace_back("psd", spectrum(r.psd));
  if (!withDetail) return members;
  members.emplace_back("welch_psd", spectrum(r.welchPsd));
  const auto& t = r.transfer;
  members.emplace_back("transfer", numberColumnsText({{"frequency_hz", t.frequency_hz},
                                                      {"gain", t.gain},
                                                      {"phase_rad", t.phase_rad},
                                                      {"coherence", t.coherence}}));
  std::string correlation;
  appendNumberArray(correlation, r.errorCorrelation);
  members.emplace_back("error_correlation_deg2", std::move(correlation));
  return members;
}

QJsonObject optionsToJson(const dsp::AnalysisOptions& o) {
  QJsonObject j{{"window", QString::fromStdString(dsp::lagWindowName(o.window))},
                {"lowest_frequency_hz", o.lowestFrequency_hz},
                {"drift_cutoff_hz", o.driftCutoff_hz},
                {"noise_cutoff_hz", o.noiseCutoff_hz},
                {"flag_share", o.flagShare},
                {"confidence", o.confidence},
                {"reference_uncertainty_deg", o.referenceUncertainty_deg},
                {"time_uncertainty_s", o.timeUncertainty_s}};
  if (o.targetReproduction) j["target_reproduction"] = *o.targetReproduction;
  if (o.maxLag_s) j["max_lag_s"] = *o.maxLag_s;
  if (o.workingBand) j["band_hz"] = bandToJson(*o.workingBand);
  if (o.calibration)
    j["calibration"] =
        QJsonObject{{"offset_deg", o.calibration->offset_deg}, {"scale", o.calibration->scale}};
  if (o.restNoise) j["rest_noise"] = restNoiseToJson(*o.restNoise);
  return j;
}

dsp::AnalysisOptions optionsFromJson(const QJsonObject& j) {
  dsp::AnalysisOptions o;
  o.window = dsp::parseLagWindow(j["window"].toString("tukey").toStdString()).value_or(o.window);
  o.lowestFrequency_hz = j["lowest_frequency_hz"].toDouble(o.lowestFrequency_hz);
  o.driftCutoff_hz = j["drift_cutoff_hz"].toDouble(o.driftCutoff_hz);
  o.noiseCutoff_hz = j["noise_cutoff_hz"].toDouble(o.noiseCutoff_hz);
  o.flagShare = j["flag_share"].toDouble(o.flagShare);
  o.confidence = j["confidence"].toDouble(o.confidence);
  o.referenceUncertainty_deg = j["reference_uncertainty_deg"].toDouble(0.0);
  o.timeUncertainty_s = j["time_uncertainty_s"].toDouble(0.0);
  if (j.contains("target_reproduction")) o.targetReproduction = j["target_reproduction"].toDouble();
  if (j.contains("max_lag_s")) o.maxLag_s = j["max_lag_s"].toDouble();
  if (j.contains("band_hz")) {
    const auto b = j["band_hz"].toArray();
    o.workingBand = dsp::Band{b.at(0).toDouble(), b.at(1).toDouble()};
  }
  if (j.contains("calibration")) {
    const auto c = j["calibration"].toObject();
    o.calibration = dsp::StaticCalibration{c["offset_deg"].toDouble(), c["scale"].toDouble(1.0)};
  }
  if (j.contains("rest_noise")) o.restNoise = restNoiseFromJson(j["rest_noise"].toObject());
  return o;
}

}  // namespace rb::json
