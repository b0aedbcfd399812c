#pragma once
// Step 5: the recording (stage 2). The stand runs the program while the sensor records; live
// strip charts of x, y and e; live amplitude spectra, target against reproduced; the live error
// PSD with σ and its confidence interval converging; progress with elapsed and remaining time;
// pause (freezes the live views, the recording goes on) and abort (controlled stop, the session
// keeps what was recorded and marks the run interrupted); link health; optional automatic stop
// once the CI is within a tolerance. The imo-msc363 test type runs its three parts (static heel,
// regular roll, irregular roll) one after the other into the session, each a run like the
// dynamic one (the same stop ramp, abort and alarms); a part that does not complete ends them.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <deque>
#include <memory>

#include "plots/live_analyzer.h"
#include "plots/spectrum_plot.h"
#include "plots/strip_chart.h"
#include "recorder/recorder.h"
#include "wizard/wizard_page.h"

namespace rb::hw {
class TestLifecycle;
}

namespace rb::ui {

class RunController;

class RecordingPage : public WizardPage {
  Q_OBJECT
 public:
  RecordingPage(TestContext& context, hw::TestLifecycle& test, QWidget* parent = nullptr);
  ~RecordingPage() override;

  bool isComplete() const override;
  bool validatePage() override;
  void start();
  void abort();
  // A controlled stop with the reason recorded in the session.
  void abort(const QString& reason);
  void setPaused(bool paused);
  void setAutoStop(bool enabled, double relativeHalfWidth);
  bool running() const;
  // How often the live PSD is refreshed at the least.
  static int analysisInterval_ms();
  bool finished() const { return finished_; }
  int liveAnalyses() const;
  const LiveAnalyzer* analyzer() const { return analyzer_.get(); }
  // Longest time the GUI thread spent handling one live block, and their count (measured runs).
  double longestBlockHandling_ms() const { return longestBlock_ms_; }

 private:
  QWidget* buildControls();
  QWidget* buildPlots();
  void onChunks(const ChunkPtr& reference, const ChunkPtr& device);
  void onProgress(const hw::RecorderProgress& p);
  void onHealth(const hw::RunEvent& event);
  void onAnalysed(const std::shared_ptr<const LiveResult>& result);
  void onFinished(const hw::RecorderResult& result);
  void appendError(const ChunkPtr& device);
  bool autoStopDue(const dsp::AnalysisResult& r) const;
  // A recorder event as the operator reads it (stand events translated), in the UI language.
  static QString eventLine(const hw::RunEvent& event);

  void connectController();
  // Starts the run of the current part (the program, or the profile's part_).
  void startPart();
  // The next profile part after a completed one; false when none is left.
  bool startNextPart(const hw::RecorderResult& result);

  hw::TestLifecycle& test_;
  std::unique_ptr<RunController> controller_;
  std::unique_ptr<LiveAnalyzer> analyzer_;
  StripChart *angles_, *error_;
  SpectrumPlot *amplitudes_, *errorPsd_;
  PlotView* convergence_;
  QProgressBar* progress_;
  QLabel *elapsed_, *sigma_, *health_;
  // A run-time alarm (red: the run was stopped on it) or warning (amber); property "severity".
  QLabel* alarm_;
  QListWidget* events_;
  QPushButton *start_, *pause_, *abort_;
  QCheckBox* autoStop_;
  QDoubleSpinBox* autoStopTolerance_;
  std::deque<std::pair<double, double>> recentReference_;  // (t, x) for e = y - x on screen
  QElapsedTimer clock_;
  double longestBlock_ms_ = 0.0;
  bool paused_ = false, finished_ = false, sealed_ = false, closing_ = false;
  std::size_t part_ = 0;       // the profile's part being run
  bool betweenParts_ = false;  // the next part is due (no run is live)
};

}  // namespace rb::ui
