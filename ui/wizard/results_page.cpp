#include "wizard/results_page.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QTabWidget>
#include <QVBoxLayout>

#include "common/background.h"
#include "common/retranslate.h"
#include "json/analysis_json.h"
#include "plots/plot_tools.h"
#include "plots/transfer_view.h"
#include "session/session_review.h"

namespace rb::ui {

QString formatSigma(double sigma_deg) {
  return QString::number(sigma_deg, 'f', 4);
}

ResultsPage::ResultsPage(TestContext& context, QWidget* parent) : WizardPage(context, parent) {
  retranslate(this, [this] {
    setTitle(tr("Results"));
    setSubTitle(
        tr("The dynamic error from the session's raw data: its PSD, RMS σ with the 95 % "
           "confidence interval, bias, where it comes from, and the diagnostics."));
  });
  psd_ = new SpectrumPlot;
  psd_->setObjectName("resultPsd");
  psd_->setLabels([] { return tr("frequency, Hz"); }, [] { return tr("error PSD, °²/Hz"); });
  psd_->setLogY(true);
  psd_->setLogX(true);
  sigma_ = new QLabel;
  sigma_->setObjectName("sigma");
  QFont big = sigma_->font();
  big.setPointSizeF(big.pointSizeF() * 1.5);
  big.setBold(true);
  sigma_->setFont(big);
  details_ = new QLabel;
  details_->setObjectName("details");
  details_->setWordWrap(true);
  details_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  flags_ = new QListWidget;
  flags_->setObjectName("flags");
  // The read-out is drawn again from the result held when the language changes.
  retranslate(flags_, "result", [this] {
    if (context_.result && !busy_) show(*context_.result);
  });
  fieldSigma_ = new QDoubleSpinBox;
  fieldSigma_->setObjectName("fieldSigma");
  fieldSigma_->setRange(0, 10);
  fieldSigma_->setDecimals(3);
  fieldSigma_->setSuffix(" °");
  retranslate(fieldSigma_, "setSpecialValueText",
              [w = fieldSigma_] { w->setSpecialValueText(tr("none")); });
  connect(fieldSigma_, &QDoubleSpinBox::valueChanged, this, &ResultsPage::updateComparison);
  comparison_ = new QLabel;
  comparison_->setObjectName("comparison");
  comparison_->setWordWrap(true);
  verdict_ = new VerdictBanner;
  auto* side = new QVBoxLayout;
  side->addWidget(verdict_);
  side->addWidget(sigma_);
  side->addWidget(details_);
  auto* field = withTitle(new QGroupBox, [] { return tr("Field trial"); });
  auto* form = new QFormLayout(field);
  form->addRow(boundLabel([] { return tr("σ measured at sea"); }), fieldSigma_);
  form->addRow(comparison_);
  side->addWidget(field);
  side->addWidget(boundLabel([] { return tr("Diagnostics"); }));
  side->addWidget(flags_, 1);
  transfer_ = new TransferView;
  transfer_->setObjectName("resultTransfer");
  auto* plots = new QTabWidget;
  plots_ = plots;
  plots->setObjectName("resultPlots");
  plots->addTab(withToolbar(psd_), QString());
  plots->addTab(transfer_, QString());
  retranslate(plots, "tabs", [plots] {
    plots->setTabText(0, tr("Error PSD"));
    plots->setTabText(1, tr("Transfer function"));
  });
  plots->addTab(buildPredictionTab(), QString());
  retranslate(plots, "predictionTab", [plots] { plots->setTabText(2, tr("In service")); });
  buildCriteriaTab();
  layOutColumns(plots, 3, side, 2);
}

bool ResultsPage::isComplete() const {
  return !busy_ && !predicting_ && context_.result.has_value();
}

QString ResultsPage::shownSigma() const {
  return sigma_->property("sigma").toString();
}

void ResultsPage::initializePage() {
  const int tab = plots_->indexOf(criteriaTab_);
  if (context_.imo && tab < 0) {
    plots_->addTab(criteriaTab_, QString());
    retranslate(plots_, "criteriaTab", [this] {
      plots_->setTabText(plots_->indexOf(criteriaTab_), tr("IMO MSC.363(92) criteria"));
    });
  }
  if (!context_.imo && tab >= 0) plots_->removeTab(tab);
  if (context_.imo) plots_->setCurrentWidget(criteriaTab_);
  if (!context_.result && !busy_) analyse();
}

void ResultsPage::analyse() {
  if (!context_.dynamicRunId) return;
  busy_ = true;
  verdict_->clearVerdict();
  bindText(sigma_, [] { return tr("Analysing…"); });
  emit completeChanged();
  session::DynamicParameters parameters;
  parameters.analysis.workingBand = context_.metadata.device.workingBand;
  const QString path = context_.sessionPath;
  const qint64 run = *context_.dynamicRunId;
  const QString actor = context_.metadata.operatorName;
  // Stored first as revision 1 of the run's analysis (the session library reseals the file);
  // the figures shown are then computed from the same raw data by the same call QA uses, and
  // the verdict is the session's, as the protocol and the browser state it.
  // imo-msc363: the criteria from the sealed session, as `rollbench-cli profile` computes them,
  // σ from the analysis just stored.
  struct Analysed {
    dsp::AnalysisResult result;
    session::VerdictInputs inputs;
    std::optional<session::ImoSessionResult> imo;
    QString imoProblem;
  };
  const bool imo = context_.imo.has_value();
  runInBackground(
      this,
      [path, run, parameters, actor, imo] {
        session::reanalyze(path, run, parameters, actor, "analysis after recording");
        const session::SessionReader reader(path);
        Analysed o{session::analyzeRun(reader, run, parameters).result,
                   session::verdictInputs(reader), std::nullopt, QString()};
        if (imo) try {
            o.imo = session::evaluateImoSession(reader);
          } catch (const std::exception& e) {
            o.imoProblem = userMessage(e);
          }
        return o;
      },
      [this](Analysed o) {
        busy_ = false;
        context_.result = o.result;
        context_.imoResult = o.imo;
        show(o.result);
        if (context_.imo) showCriteria(o.imo, o.imoProblem);
        verdict_->setVerdict(session::decideVerdict(o.inputs), o.inputs);
        emit completeChanged();
        predict();
      },
      [this](const QString& error) {
        busy_ = false;
        bindText(sigma_, [] { return tr("No result"); });
        showProblem(error);
        emit failed(tr("Analysis"), error);
        emit completeChanged();
      });
}

}  // namespace rb::ui
