#pragma once
// Step 4: linearity (stage 1 of the method). Harmonic runs over a grid of periods and
// amplitudes (the paper: T = 3, 5, 7, 10 s; ±2, ±5, ±10°), each fitted with a sine at the known
// frequency; the table K(T, A) laid out like the paper's (periods down, amplitudes across) fills
// as the runs finish, and a Qt Charts chart shows K against period per amplitude with pass/fail.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <memory>

#include "plots/linearity_chart.h"
#include "plots/strip_chart.h"
#include "program/linearity.h"
#include "recorder/recorder.h"
#include "wizard/wizard_page.h"

namespace rb::hw {
class TestLifecycle;
}

namespace rb::ui {

class RunController;

class LinearityPage : public WizardPage {
  Q_OBJECT
 public:
  LinearityPage(TestContext& context, hw::TestLifecycle& test, QWidget* parent = nullptr);
  ~LinearityPage() override;

  bool isComplete() const override;
  bool validatePage() override;
  void setGrid(const QString& periods, const QString& amplitudes, int cycles);
  void setSkipped(bool skipped) { skip_->setChecked(skipped); }
  void run();
  bool running() const { return running_; }
  // A controlled stop of the live grid point; the remaining points are dropped.
  void abort(const QString& reason);
  const program::LinearityTable& table() const { return table_; }

 private:
  struct GridPoint {
    double period_s, amplitude_deg;
  };
  bool parseGrid(std::vector<GridPoint>& grid);
  // What point of the grid the stand cannot move (angle, rate, acceleration or frequency beyond
  // its limits), checked before the first point runs; empty when all fit.
  QString gridProblem(const std::vector<GridPoint>& grid) const;
  double pointDuration_s(const GridPoint& point) const;
  void showProgress();
  void runNext();
  void onPointFinished(const hw::RecorderResult& result);
  void onPointFitted(const program::LinearityPoint& point);
  void stopGrid(const QString& problem);
  void connectController();
  void finish();
  void showTable();

  hw::TestLifecycle& test_;
  QLineEdit *periods_, *amplitudes_;
  QSpinBox* cycles_;
  QDoubleSpinBox* tolerance_;
  QCheckBox* skip_;
  QPushButton *run_, *stop_;
  QProgressBar* progress_;
  QLabel* eta_;
  QTableWidget* grid_;
  LinearityChart* chart_;
  StripChart* live_;
  QLabel* summary_;
  std::unique_ptr<RunController> controller_;
  std::vector<GridPoint> pending_;
  program::StandProgram pointProgram_;  // of the point running
  std::vector<program::LinearityPoint> points_;
  std::size_t gridSize_ = 0;
  program::LinearityTable table_;
  std::optional<qint64> lastRun_;
  bool running_ = false, done_ = false, stopRequested_ = false;
};

// Parses "3, 5, 7, 10" (separated by commas, semicolons or spaces); empty on bad input.
std::vector<double> parseNumberList(const QString& text);

}  // namespace rb::ui
