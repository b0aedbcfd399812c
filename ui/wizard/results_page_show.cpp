// The results page's read-out of an analysis result.
#include <cmath>

#include "wizard/results_page.h"

namespace rb::ui {

namespace {

QString percent(double share) {
  return QString::number(100.0 * share, 'f', 1) + " %";
}

// The engine's diagnostic flags, as the operator reads them.
QString flagText(const std::string& flag) {
  if (flag == "low-frequency drift") return ResultsPage::tr("low-frequency drift");
  if (flag == "high-frequency noise") return ResultsPage::tr("high-frequency noise");
  return QString::fromStdString(flag);
}

}  // namespace

void ResultsPage::show(const dsp::AnalysisResult& r) {
  psd_->removeCurves();
  psd_->setCurve(tr("error PSD G(f)"), QColor(214, 39, 40), r.psd);
  psd_->setCurve(tr("Welch cross-check"), QColor(150, 150, 150), r.welchPsd);
  psd_->setBand(r.band);
  psd_->fitToData();
  psd_->replot();
  const QString sigma = formatSigma(r.errorRms_deg);
  sigma_->setProperty("sigma", sigma);
  sigma_->setText(tr("σ = %1°  (95 % CI %2–%3°)")
                      .arg(sigma)
                      .arg(r.ciLow_deg, 0, 'f', 4)
                      .arg(r.ciHigh_deg, 0, 'f', 4));
  QStringList lines;
  lines << tr("Bias (static error, removed): %1°").arg(r.bias_deg, 0, 'f', 4);
  lines << tr("Error variance %1 °², %2 samples at %3 Hz over %4 s, M = %5 s (%6)")
               .arg(r.errorVariance_deg2, 0, 'g', 4)
               .arg(r.samples)
               .arg(r.sampleRate_hz, 0, 'f', 1)
               .arg(r.duration_s, 0, 'f', 0)
               .arg(r.maxLag_s, 0, 'f', 1)
               .arg(QString::fromStdString(dsp::lagWindowName(r.window)));
  lines << tr("Motion-correlated error: %1 of the variance (gain and phase errors); noise and "
              "drift: %2")
               .arg(percent(r.motionShare))
               .arg(percent(1.0 - r.motionShare));
  lines << tr("Apparent latency: %1 ms").arg(1000.0 * r.latency_s, 0, 'f', 1);
  if (r.band) {
    lines << tr("In the working band %1–%2 Hz: σ = %3°; below %4, above %5")
                 .arg(r.band->low_hz)
                 .arg(r.band->high_hz)
                 .arg(r.bandRms_deg, 0, 'f', 4)
                 .arg(percent(r.shareBelowBand))
                 .arg(percent(r.shareAboveBand));
  }
  lines << tr("Cross-checks: sample RMS %1°, Welch %2°")
               .arg(r.sampleRms_deg, 0, 'f', 4)
               .arg(r.welchRms_deg, 0, 'f', 4);
  if (context_.recordingInterrupted) {
    lines << tr("The run was interrupted (%1): the result covers what was recorded.")
                 .arg(context_.recordingDetail);
  }
  details_->setText(lines.join('\n'));
  flags_->clear();
  for (const auto& flag : r.diagnostics.flags) flags_->addItem("⚑ " + flagText(flag));
  for (const auto& peak : r.diagnostics.peaks) {
    flags_->addItem(tr("peak at %1 Hz: %2 of the variance")
                        .arg(peak.frequency_hz, 0, 'f', 3)
                        .arg(percent(peak.share)));
  }
  if (flags_->count() == 0) flags_->addItem(tr("no flags raised"));
  updateComparison();
}

void ResultsPage::updateComparison() {
  const double field = fieldSigma_->value();
  if (field <= 0 || !context_.result) {
    context_.fieldTrialSigma_deg.reset();
    comparison_->setText(
        tr("Enter the σ of a sea trial to compare (the paper: 0.36° on the stand, "
           "0.28° at sea against a fibre-optic INS)."));
    return;
  }
  context_.fieldTrialSigma_deg = field;
  const double stand = context_.result->errorRms_deg;
  comparison_->setText(tr("Stand σ %1° against sea-trial σ %2°: ratio %3 (the paper: 0.36 / 0.28 "
                          "= 1.29)")
                           .arg(stand, 0, 'f', 3)
                           .arg(field, 0, 'f', 3)
                           .arg(stand / field, 0, 'f', 2));
}

}  // namespace rb::ui
