#pragma once
// Step 3: the stand program — synthesised from the target spectrum within the stand's limits
// (or the field record replayed as a waveform), shown as an editable table of harmonics, the
// limit checks, a preview of the waveform and the predicted spectrum against the target; and an
// equalisation trial run that corrects the program from what the stand actually did.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <memory>

#include "plots/spectrum_plot.h"
#include "program/equalisation.h"
#include "program/synthesis.h"
#include "recorder/recorder.h"
#include "wizard/wizard_page.h"

namespace rb::hw {
class TestLifecycle;
}

namespace rb::ui {

class StandLimitsBox;

class RunController;

class ProgramPage : public WizardPage {
  Q_OBJECT
 public:
  ProgramPage(TestContext& context, hw::TestLifecycle& test, QWidget* parent = nullptr);
  ~ProgramPage() override;

  void initializePage() override;
  bool isComplete() const override;
  bool validatePage() override;
  void synthesise();
  void startTrial();
  bool busy() const { return busy_; }
  bool trialRunning() const;
  // A controlled stop of a live trial run; the equalisation ends there.
  void abortTrial(const QString& reason);
  void setDuration(double seconds) { duration_->setValue(seconds); }
  void setHarmonics(int count) { harmonics_->setValue(count); }
  program::StandLimits limits() const;

 private:
  QWidget* buildOptions();
  void showProgram(const program::StandProgram& p, const program::Prediction& prediction);
  void fillTable(const program::StandProgram& p);
  void onTableEdited(int row, int column);
  void repredict();
  void showChecks(const program::StandProgram& p, const program::Prediction& prediction);
  void showPredictedSpectrum(const program::Prediction& prediction);
  void runTrialIteration();
  void onTrialFinished(const hw::RecorderResult& result);
  void onTrialAnalysed(const program::EqualisationStep& step);
  void setBusy(bool busy);

  QSpinBox *harmonics_, *seed_;
  QDoubleSpinBox *duration_, *ramp_;
  StandLimitsBox* limits_;
  QComboBox *phases_, *kind_;
  QPushButton *synthesise_, *trial_, *stopTrial_;
  QProgressBar* trialProgress_;
  QTableWidget* table_;
  QListWidget* checks_;
  PlotView* preview_;
  SpectrumPlot* predicted_;
  std::unique_ptr<program::Equaliser> equaliser_;
  std::unique_ptr<RunController> trialRun_;
  bool busy_ = false, filling_ = false, stopRequested_ = false;
  bool withinLimits_ = false;
};

}  // namespace rb::ui
