// The results page's read-out of an analysis result.
#include <cmath>

#include "common/retranslate.h"
#include "plots/transfer_view.h"
#include "wizard/results_page.h"

namespace rb::ui {

namespace {

QString percent(double share) {
  return QLocale().toString(100.0 * share, 'f', 1) + " %";
}

// The engine's diagnostic flags, as the operator reads them.
QString flagText(const std::string& flag) {
  if (flag == "low-frequency drift") return ResultsPage::tr("low-frequency drift");
  if (flag == "high-frequency noise") return ResultsPage::tr("high-frequency noise");
  return QString::fromStdString(flag);
}

}  // namespace

void ResultsPage::show(const dsp::AnalysisResult& r) {
  transfer_->setTransfer(r.transfer);
  psd_->removeCurves();
  psd_->setCurve([] { return tr("error PSD G(f)"); }, QColor(214, 39, 40), r.psd);
  psd_->setCurve([] { return tr("Welch cross-check"); }, QColor(150, 150, 150), r.welchPsd);
  psd_->setBand(r.band);
  psd_->fitToData();
  psd_->replot();
  const QString sigma = formatSigma(r.errorRms_deg);
  sigma_->setProperty("sigma", sigma);
  bindText(sigma_, [sigma = r.errorRms_deg, low = r.ciLow_deg, high = r.ciHigh_deg] {
    const QLocale l;
    return tr("σ = %1°  (95 % CI %2–%3°)")
        .arg(l.toString(sigma, 'f', 4), l.toString(low, 'f', 4), l.toString(high, 'f', 4));
  });
  QStringList lines;
  const QLocale l;
  const auto& u = r.uncertainty;
  if (u.expanded_deg > 0)
    lines << tr("Expanded uncertainty of σ: U = %1° (k = %2 for 95 %, ν_eff = %3; u_c = %4°)")
                 .arg(l.toString(u.expanded_deg, 'f', 4), l.toString(u.coverageFactor, 'f', 2),
                      l.toString(u.effectiveDof, 'f', 0), l.toString(u.combined_deg, 'f', 4));
  lines << tr("Bias (static error, removed): %1°").arg(l.toString(r.bias_deg, 'f', 4));
  if (r.staticOffset)
    lines << tr("Offset at rest %1° (u = %2°, %3 s of rest); dynamic bias b = %4° (u = %5°)")
                 .arg(l.toString(r.staticOffset->offset_deg, 'f', 4),
                      l.toString(r.staticOffset->uncertainty_deg, 'f', 4),
                      l.toString(r.staticOffset->duration_s, 'f', 1),
                      l.toString(r.dynamicBias_deg, 'f', 4),
                      l.toString(r.dynamicBiasUncertainty_deg, 'f', 4));
  lines << tr("Total error √(b² + σ²) = %1° (u = %2°)")
               .arg(l.toString(r.totalError_deg, 'f', 4),
                    l.toString(r.totalErrorUncertainty_deg, 'f', 4));
  lines << tr("Error variance %1 °², %2 samples at %3 Hz over %4 s, M = %5 s (%6)")
               .arg(QLocale().toString(r.errorVariance_deg2, 'g', 4))
               .arg(QLocale().toString(qlonglong(r.samples)))
               .arg(QLocale().toString(r.sampleRate_hz, 'f', 1))
               .arg(QLocale().toString(r.duration_s, 'f', 0))
               .arg(QLocale().toString(r.maxLag_s, 'f', 1))
               .arg(QString::fromStdString(dsp::lagWindowName(r.window)));
  lines << tr("Motion-correlated error: %1 of the variance (gain and phase errors); noise and "
              "drift: %2")
               .arg(percent(r.motionShare))
               .arg(percent(1.0 - r.motionShare));
  lines << tr("Apparent latency: %1 ms").arg(QLocale().toString(1000.0 * r.latency_s, 'f', 1));
  if (r.band) {
    lines << tr("In the working band %1–%2 Hz: σ = %3°; below %4, above %5")
                 .arg(QLocale().toString(r.band->low_hz))
                 .arg(QLocale().toString(r.band->high_hz))
                 .arg(QLocale().toString(r.bandRms_deg, 'f', 4))
                 .arg(percent(r.shareBelowBand))
                 .arg(percent(r.shareAboveBand));
  }
  lines << tr("Cross-checks: sample RMS %1°, Welch %2°")
               .arg(QLocale().toString(r.sampleRms_deg, 'f', 4))
               .arg(QLocale().toString(r.welchRms_deg, 'f', 4));
  if (context_.recordingInterrupted) {
    lines << tr("The run was interrupted (%1): the result covers what was recorded.")
                 .arg(storedText(context_.recordingDetail));
  }
  details_->setText(lines.join('\n'));
  flags_->clear();
  for (const auto& flag : r.diagnostics.flags) flags_->addItem("⚑ " + flagText(flag));
  for (const auto& peak : r.diagnostics.peaks) {
    // A "peak" in the lowest bin is the error's slow part (an offset or a drift), not a line.
    const double resolution = r.psd.step_hz();
    flags_->addItem(peak.frequency_hz < resolution
                        ? tr("slow part below %1 Hz (offset or drift): %2 of the variance")
                              .arg(QLocale().toString(resolution, 'g', 2))
                              .arg(percent(peak.share))
                        : tr("peak at %1 Hz: %2 of the variance")
                              .arg(QLocale().toString(peak.frequency_hz, 'g', 3))
                              .arg(percent(peak.share)));
  }
  if (flags_->count() == 0) flags_->addItem(tr("no flags raised"));
  updateComparison();
}

void ResultsPage::updateComparison() {
  const double field = fieldSigma_->value();
  const bool entered = field > 0 && context_.result;
  if (entered)
    context_.fieldTrialSigma_deg = field;
  else
    context_.fieldTrialSigma_deg.reset();
  if (prediction_) session::setFieldTrial(*prediction_, context_.fieldTrialSigma_deg);
  showPrediction();
  const QString predicted = predictionComparison();
  if (!entered) {
    bindText(comparison_, [predicted] {
      return QStringList{tr("Enter the σ of a sea trial to compare (the paper: 0.36° on the "
                            "stand, 0.28° at sea against a fibre-optic INS)."),
                         predicted}
          .join('\n')
          .trimmed();
    });
    return;
  }
  const double stand = context_.result->errorRms_deg;
  bindText(comparison_, [stand, field, predicted] {
    return QStringList{tr("Stand σ %1° against sea-trial σ %2°: ratio %3 (the paper: 0.36 / 0.28 "
                          "= 1.29)")
                           .arg(QLocale().toString(stand, 'f', 3))
                           .arg(QLocale().toString(field, 'f', 3))
                           .arg(QLocale().toString(stand / field, 'f', 2)),
                       predicted}
        .join('\n')
        .trimmed();
  });
}

}  // namespace rb::ui
