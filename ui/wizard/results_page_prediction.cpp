// The results page's prediction in service: the dynamic run's H and noise applied to the
// conditions page's operating condition (session::predictForSession, as `rollbench-cli predict
// --session` computes it), with the lever arms of the session, the paper's comparison (σ on the
// stand, predicted, at sea) and E_n; stored in the session as a "prediction" analysis.
#include <QScrollArea>
#include <QVBoxLayout>

#include "common/background.h"
#include "common/retranslate.h"
#include "wizard/results_page.h"

namespace rb::ui {
namespace {

QString deg(double v) {
  return QLocale().toString(v, 'f', 4) + QStringLiteral("°");
}

QString metres(const std::optional<double>& v) {
  return v ? ResultsPage::tr("%1 m").arg(QLocale().toString(*v)) : ResultsPage::tr("not given");
}

}  // namespace

session::Condition ResultsPage::conditionOf(const OperatingConditions& c) {
  session::Condition out;
  out.source = c.source;
  if (c.record) {
    out.kind = QStringLiteral("field");
    out.spectrum = program::recordCondition(*c.record);
  } else {
    out.kind = QStringLiteral("model");
    out.spectrum.psd = c.spectrum.psd;  // exact by definition: no sampling term
  }
  return out;
}

QWidget* ResultsPage::buildPredictionTab() {
  predictionLabel_ = new QLabel;
  predictionLabel_->setObjectName("prediction");
  predictionLabel_->setWordWrap(true);
  predictionLabel_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  predictionLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  predictionLabel_->setMargin(8);
  auto* scroll = new QScrollArea;
  scroll->setObjectName("predictionTab");
  scroll->setWidgetResizable(true);
  scroll->setWidget(predictionLabel_);
  return scroll;
}

QString ResultsPage::predictionText() const {
  return predictionLabel_->text();
}

void ResultsPage::predict() {
  prediction_.reset();
  storedFieldTrial_.reset();
  if (!context_.conditions || !context_.dynamicRunId) {
    bindText(predictionLabel_, [] {
      return tr(
          "No prediction in service: no operating condition was chosen on the conditions "
          "page.");
    });
    return;
  }
  predicting_ = true;
  bindText(predictionLabel_, [] { return tr("Predicting the error in service…"); });
  emit completeChanged();
  struct Predicted {
    session::SessionPrediction prediction;
    QString storeProblem;
  };
  const QString path = context_.sessionPath, actor = context_.metadata.operatorName;
  const qint64 run = *context_.dynamicRunId;
  const OperatingConditions conditions = *context_.conditions;
  const std::optional<double> field = context_.fieldTrialSigma_deg;
  runInBackground(
      this,
      [path, run, conditions, field, actor] {
        Predicted o{session::predictForSession(path, run, conditionOf(conditions)), QString()};
        session::setFieldTrial(o.prediction, field);
        try {
          session::storePrediction(path, o.prediction, actor);
        } catch (const std::exception& e) {
          o.storeProblem = userMessage(e);
        }
        return o;
      },
      [this](Predicted o) {
        predicting_ = false;
        prediction_ = std::move(o.prediction);
        if (o.storeProblem.isEmpty())
          storedFieldTrial_ = prediction_->fieldTrial_deg;
        else
          showProblem(o.storeProblem);
        updateComparison();  // also draws the prediction with the sea trial as entered now
        emit completeChanged();
      },
      [this](const QString& error) {
        predicting_ = false;
        bindText(predictionLabel_,
                 [error] { return tr("No prediction in service: %1").arg(error); });
        emit completeChanged();
      });
}

void ResultsPage::showPrediction() {
  if (!prediction_) return;
  const auto p = *prediction_;
  const auto& shown = p.report.prediction;
  predictionLabel_->setProperty("predictedSigma", shown.predictedRms_deg);
  predictionLabel_->setProperty("predictedU", shown.uncertainty.expanded_deg);
  predictionLabel_->setProperty("uncoveredShare", shown.uncoveredShare);
  bindText(predictionLabel_, [p] {
    const auto& r = p.report.prediction;
    const QLocale l;
    QStringList lines;
    lines << tr(
        "Prediction in service — an opinion and interpretation (ISO/IEC 17025 7.8.7), "
        "not a measurement result.");
    lines << tr("Operating condition: %1").arg(p.report.conditionSource);
    lines << tr("Its roll: RMS %1, peak period %2 s")
                 .arg(deg(r.rollRms_deg), l.toString(r.rollPeakPeriod_s, 'f', 1));
    lines << QString();
    lines << tr("Predicted σ in service = %1 ± %2 (U, k = %3)")
                 .arg(deg(r.predictedRms_deg), deg(r.uncertainty.expanded_deg),
                      l.toString(r.uncertainty.coverageFactor, 'f', 2));
    lines << tr("Of it: from the motion %1, from the noise %2")
                 .arg(deg(r.motion_deg), deg(r.noise_deg));
    lines << tr("H(f) of run %1 covers %2–%3 Hz")
                 .arg(p.run)
                 .arg(l.toString(r.band.low_hz, 'g', 3), l.toString(r.band.high_hz, 'g', 3));
    if (r.uncoveredShare > 0)
      lines << tr("⚠ %1 % of the roll's variance lies outside that band: not extrapolated, "
                  "not in the prediction.")
                   .arg(l.toString(100.0 * r.uncoveredShare, 'f', 1));
    else
      lines << tr("All of the roll's variance lies inside that band.");
    if (p.report.linearity && p.report.linearity->amplitudeDependent)
      lines << tr("⚠ The linearity table shows K changing with amplitude beyond its uncertainty "
                  "(at %1 s, K spread %2): the linear prediction is approximate, by up to "
                  "about %3.")
                   .arg(l.toString(p.report.linearity->period_s, 'g', 3),
                        l.toString(p.report.linearity->gainSpread, 'f', 4),
                        deg(p.report.linearity->effect_deg));
    lines << tr("Lever arm: on the stand %1, on the ship %2")
                 .arg(metres(p.leverArms.stand_m), metres(p.leverArms.ship_m));
    lines << (p.leverArmsApplied
                  ? tr("H moved from the stand's lever arm to the ship's.")
                  : tr("H not moved (both lever arms are needed): the sensor is assumed mounted "
                       "on the ship as on the stand."));
    lines << QString();
    lines << tr("The paper's comparison:");
    lines << tr("σ on the stand %1 (U %2)").arg(deg(p.stand_deg), deg(p.standU_deg));
    lines << tr("σ predicted for the condition %1 (U %2)")
                 .arg(deg(r.predictedRms_deg), deg(r.uncertainty.expanded_deg));
    if (p.fieldTrial_deg)
      lines << tr("σ of the sea trial %1 (U not given: 0 in E_n)").arg(deg(*p.fieldTrial_deg));
    else
      lines << tr("σ of the sea trial: enter it beside, under Field trial.");
    lines << tr("E_n stand–prediction %1").arg(l.toString(p.enStandPrediction, 'f', 2));
    if (p.enPredictionField)
      lines << tr("E_n prediction–sea trial %1, stand–sea trial %2")
                   .arg(l.toString(*p.enPredictionField, 'f', 2),
                        l.toString(*p.enStandField, 'f', 2));
    return lines.join('\n');
  });
}

QString ResultsPage::predictionComparison() const {
  if (!prediction_) return {};
  const auto& r = prediction_->report.prediction;
  return tr("Predicted for the condition: σ %1° (U %2°)")
      .arg(QLocale().toString(r.predictedRms_deg, 'f', 3),
           QLocale().toString(r.uncertainty.expanded_deg, 'f', 3));
}

bool ResultsPage::storePredictionIfChanged() {
  if (!prediction_ || !storedFieldTrial_ || *storedFieldTrial_ == prediction_->fieldTrial_deg)
    return true;
  // A small write (one analysis row, the file resealed) the operator asked for by moving on.
  return attempt(tr("Prediction in service"), [this] {
    session::storePrediction(context_.sessionPath, *prediction_, context_.metadata.operatorName);
    storedFieldTrial_ = prediction_->fieldTrial_deg;
  });
}

bool ResultsPage::validatePage() {
  return storePredictionIfChanged();
}

}  // namespace rb::ui
