#pragma once
// Step 6: the results, computed from the session file exactly as QA and the CLI compute them
// (session::analyzeRun → dsp::analyzeRecords) and stored in it as an analysis: the error PSD
// with the working band shaded; σ, bias and the CI; the split of the error into the part the
// motion explains and noise, and the latency; diagnostic flags; and the comparison with a
// field-trial σ when one is entered (the paper: 0.36° on the stand, 0.28° at sea). For the
// imo-msc363 test type, also the profile's four criteria (session::evaluateImoSession) with σ.
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QTabWidget>
#include <QTableWidget>

#include "common/verdict_banner.h"
#include "plots/spectrum_plot.h"
#include "session/session_prediction.h"
#include "wizard/wizard_page.h"

namespace rb::ui {

class TransferView;

class ResultsPage : public WizardPage {
  Q_OBJECT
 public:
  explicit ResultsPage(TestContext& context, QWidget* parent = nullptr);

  void initializePage() override;
  bool isComplete() const override;
  bool busy() const { return busy_; }
  // The σ on the page, as shown (deg), for checks against the core.
  QString shownSigma() const;
  // The session's one verdict as the banner shows it (PASS / FAIL / NO STATEMENT, translated).
  const VerdictBanner* verdictBanner() const { return verdict_; }
  void setFieldTrialSigma(double sigma_deg) { fieldSigma_->setValue(sigma_deg); }
  bool predicting() const { return predicting_; }
  // The prediction the page shows (nullopt before it, or when there is none).
  const std::optional<session::SessionPrediction>& prediction() const { return prediction_; }
  // What the prediction tab shows, as plain text (tests, screenshots).
  QString predictionText() const;
  // How a condition of the conditions page enters the prediction.
  static session::Condition conditionOf(const OperatingConditions& conditions);

  bool validatePage() override;

 private:
  void analyse();
  void show(const dsp::AnalysisResult& r);
  void updateComparison();
  QWidget* buildPredictionTab();
  void predict();
  void showPrediction();
  QString predictionComparison() const;
  // Stores the prediction with the sea trial's σ as entered, if that changed since it was stored.
  bool storePredictionIfChanged();
  void buildCriteriaTab();
  // The imo-msc363 criteria (or why there are none) in their tab.
  void showCriteria(const std::optional<session::ImoSessionResult>& result, const QString& problem);

  SpectrumPlot* psd_;
  TransferView* transfer_;
  QLabel *sigma_, *details_, *comparison_;
  VerdictBanner* verdict_;
  QListWidget* flags_;
  QTabWidget* plots_;
  QWidget* criteriaTab_;
  QTableWidget* criteria_;
  QLabel* criteriaNote_;
  QString criteriaProblem_;
  QDoubleSpinBox* fieldSigma_;
  QLabel* predictionLabel_;
  std::optional<session::SessionPrediction> prediction_;
  std::optional<std::optional<double>> storedFieldTrial_;  // what the stored prediction holds
  bool busy_ = false, predicting_ = false;
};

// How σ is written on the results page and in tests: 4 decimals, in degrees.
QString formatSigma(double sigma_deg);
// How a criterion's value (deg or s) is written on the results page: 3 decimals.
QString formatCriterion(double value);

}  // namespace rb::ui
