#pragma once
// The optional rest step before stage 1 (issue 15): the stand holds still at 0° (a program of
// no motion, through the same run machinery and safety as every run) while the sensor is
// recorded for a set time; then, on a pool thread, the overlapping Allan deviation of its angle
// over octave taus with 68 % intervals and the IEEE Std 952 noise terms, shown on log-log axes
// with their slopes and in a table, and stored as the rest run's "noise" analysis. The session's
// budget of σ reads it (sensor drift at rest, docs/method.md "Budget").
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QJsonObject>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <memory>

#include "program/stand_program.h"
#include "recorder/recorder.h"
#include "wizard/wizard_page.h"

namespace rb::hw {
class TestLifecycle;
}

namespace rb::ui {

class RunController;
class AllanPlot;
class StripChart;

class RestPage : public WizardPage {
  Q_OBJECT
 public:
  RestPage(TestContext& context, hw::TestLifecycle& test, QWidget* parent = nullptr);
  ~RestPage() override;

  bool isComplete() const override;
  bool validatePage() override;
  void setSkipped(bool skipped) { skip_->setChecked(skipped); }
  void setDuration_min(double minutes) { duration_->setValue(minutes); }
  void run();
  bool running() const { return running_; }
  bool busy() const { return running_ || analysing_; }
  // A controlled stop of the rest run (the stand ramps down; nothing is analysed).
  void abort(const QString& reason);
  // The stored noise result (the allan JSON shape), empty until analysed.
  const QJsonObject& result() const { return result_; }
  AllanPlot* plot() const { return plot_; }

 private:
  void connectController();
  void onFinished(const hw::RecorderResult& result);
  void onAnalysed(const QJsonObject& result);
  void stopWith(const QString& problem);
  void showProgress(double done_s);
  void showTable();

  hw::TestLifecycle& test_;
  QDoubleSpinBox* duration_;
  QCheckBox* skip_;
  QPushButton *run_, *stop_;
  QProgressBar* progress_;
  QTableWidget* table_;
  AllanPlot* plot_;
  StripChart* live_;
  QLabel* summary_;
  std::unique_ptr<RunController> controller_;
  program::StandProgram program_;
  QJsonObject result_;
  bool running_ = false, analysing_ = false, done_ = false;
};

}  // namespace rb::ui
