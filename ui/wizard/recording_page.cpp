#include "wizard/recording_page.h"

#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "common/retranslate.h"
#include "plots/plot_tools.h"
#include "recorder/test_lifecycle.h"
#include "wizard/run_controller.h"

namespace rb::ui {

namespace {

// The live error PSD is refreshed at least once a second of wall time (issue 14 asks >= 1 Hz):
// aimed at every 750 ms, so that an analysis that takes ~0.3 s longer than the recent ones (they
// jump from ~150 to ~400 ms at 900 k samples on an idle 2-core machine) still ends within 1 s.
constexpr int kAnalysisInterval_ms = 750;

}  // namespace

RecordingPage::RecordingPage(TestContext& context, hw::TestLifecycle& test, QWidget* parent)
    : WizardPage(context, parent), test_(test), controller_(std::make_unique<RunController>(test)) {
  retranslate(this, [this] {
    setTitle(tr("Recording"));
    setSubTitle(
        tr("Stage 2: the stand reproduces the program while the sensor records on the same "
           "clock. The error PSD and σ are estimated live as the record grows."));
  });
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildControls());
  layout->addWidget(buildPlots(), 1);
  addProblemLine();
  connectController();
}

RecordingPage::~RecordingPage() {
  if (analyzer_) analyzer_->waitForIdle();
}

QWidget* RecordingPage::buildControls() {
  auto* box = new QWidget;
  auto* row = new QHBoxLayout(box);
  row->setContentsMargins(0, 0, 0, 0);
  start_ = withText(new QPushButton, [] { return tr("&Start"); });
  start_->setObjectName("startRecording");
  pause_ = withText(new QPushButton, [] { return tr("&Pause view"); });
  pause_->setObjectName("pauseView");
  pause_->setCheckable(true);
  bindToolTip(pause_, [] { return tr("Freezes the live plots; the recording goes on"); });
  abort_ = withText(new QPushButton, [] { return tr("&Abort"); });
  abort_->setObjectName("abortRecording");
  pause_->setEnabled(false);
  abort_->setEnabled(false);
  connect(start_, &QPushButton::clicked, this, &RecordingPage::start);
  connect(pause_, &QPushButton::toggled, this, &RecordingPage::setPaused);
  connect(abort_, &QPushButton::clicked, this, [this] { abort(); });
  autoStop_ = withText(new QCheckBox, [] { return tr("Stop when U(σ) is within ±"); });
  autoStop_->setObjectName("autoStop");
  autoStopTolerance_ = new QDoubleSpinBox;
  autoStopTolerance_->setRange(0.5, 50);
  autoStopTolerance_->setValue(5);
  autoStopTolerance_->setSuffix(" %");
  progress_ = new QProgressBar;
  progress_->setObjectName("progress");
  progress_->setRange(0, 1000);
  elapsed_ = new QLabel;
  elapsed_->setObjectName("elapsed");
  sigma_ = new QLabel;
  sigma_->setObjectName("liveSigma");
  health_ = new QLabel;
  health_->setObjectName("health");
  sigma_->setWordWrap(true);
  health_->setWordWrap(true);
  row->addWidget(start_);
  row->addWidget(pause_);
  row->addWidget(abort_);
  row->addWidget(autoStop_);
  row->addWidget(autoStopTolerance_);
  row->addWidget(progress_, 1);
  row->addWidget(elapsed_);
  return box;
}

QWidget* RecordingPage::buildPlots() {
  auto* widget = new QWidget;
  auto* grid = new QGridLayout(widget);
  grid->setContentsMargins(0, 0, 0, 0);
  angles_ = new StripChart;
  angles_->setLabels([] { return tr("time, s"); }, [] { return tr("angle, °"); });
  angles_->addChannel([] { return tr("stand x"); }, QColor(31, 119, 180));
  angles_->addChannel([] { return tr("sensor y"); }, QColor(255, 127, 14));
  error_ = new StripChart;
  error_->setLabels([] { return tr("time, s"); }, [] { return tr("error e = y − x, °"); });
  error_->addChannel([] { return tr("e"); }, QColor(214, 39, 40));
  amplitudes_ = new SpectrumPlot;
  amplitudes_->setObjectName("liveAmplitudes");
  amplitudes_->setLabels([] { return tr("frequency, Hz"); }, [] { return tr("amplitude, °"); });
  errorPsd_ = new SpectrumPlot;
  errorPsd_->setObjectName("liveErrorPsd");
  errorPsd_->setLabels([] { return tr("frequency, Hz"); }, [] { return tr("error PSD, °²/Hz"); });
  errorPsd_->setLogY(true);
  errorPsd_->setLogX(true);
  convergence_ = new PlotView;
  convergence_->setLabels([] { return tr("record length, s"); },
                          [] { return tr("σ and 95 % CI, °"); });
  convergence_->addLine([] { return tr("σ"); }, QColor(214, 39, 40));
  convergence_->addLine([] { return tr("CI low"); }, QColor(150, 150, 150));
  convergence_->addLine([] { return tr("CI high"); }, QColor(150, 150, 150));
  alarm_ = new QLabel;
  alarm_->setObjectName("alarm");
  alarm_->setWordWrap(true);
  alarm_->setStyleSheet(
      "QLabel { background: #c62828; color: white; font-weight: bold; "
      "padding: 6px; }");
  alarm_->hide();
  events_ = new QListWidget;
  events_->setObjectName("events");
  // The recorder's events are kept with each line and shown again in the new language.
  retranslate(events_, "events", [this] {
    for (int i = 0; i < events_->count(); ++i) {
      QListWidgetItem* item = events_->item(i);
      const QVariant event = item->data(Qt::UserRole);
      if (event.isValid()) item->setText(eventLine(event.value<hw::RunEvent>()));
    }
  });
  auto* status = withTitle(new QGroupBox, [] { return tr("Estimate and link health"); });
  auto* statusLayout = new QVBoxLayout(status);
  statusLayout->addWidget(alarm_);
  statusLayout->addWidget(sigma_);
  statusLayout->addWidget(health_);
  statusLayout->addWidget(events_, 1);
  grid->addWidget(withToolbar(angles_), 0, 0);
  grid->addWidget(withToolbar(error_), 1, 0);
  grid->addWidget(withToolbar(amplitudes_), 0, 1);
  grid->addWidget(withToolbar(errorPsd_), 1, 1);
  grid->addWidget(withToolbar(convergence_), 0, 2);
  grid->addWidget(status, 1, 2);
  for (int i = 0; i < 3; ++i) grid->setColumnStretch(i, 1);
  for (int i = 0; i < 2; ++i) grid->setRowStretch(i, 1);
  return widget;
}

int RecordingPage::analysisInterval_ms() {
  return kAnalysisInterval_ms;
}

bool RecordingPage::running() const {
  return controller_ && (controller_->running() || betweenParts_);
}
int RecordingPage::liveAnalyses() const {
  return analyzer_ ? analyzer_->completed() : 0;
}

bool RecordingPage::isComplete() const {
  return finished_ && !running() && context_.dynamicRunId.has_value();
}

// The results read the sealed file: Next seals the session on the store's thread and moves on
// once it is closed. Until then (or after Back) another dynamic run may still be recorded.
bool RecordingPage::validatePage() {
  if (sealed_) return true;
  if (closing_) return false;
  if (!isComplete()) {
    showProblem(running() ? tr("The recording is still running.")
                          : tr("Start the recording; the results need it."));
    return false;
  }
  closing_ = true;
  showProblem(tr("Sealing the session file…"));
  test_.session().close();
  return false;
}

void RecordingPage::setAutoStop(bool enabled, double relativeHalfWidth) {
  autoStop_->setChecked(enabled);
  autoStopTolerance_->setValue(100.0 * relativeHalfWidth);
}

void RecordingPage::setPaused(bool paused) {
  paused_ = paused;
  if (pause_->isChecked() != paused) pause_->setChecked(paused);
  bindText(pause_, [paused] { return paused ? tr("&Resume view") : tr("&Pause view"); });
}

void RecordingPage::abort() {
  abort(tr("aborted by the operator"));
}

void RecordingPage::abort(const QString& reason) {
  if (betweenParts_) {  // no run is live: the parts left are dropped
    betweenParts_ = false;
    events_->addItem(tr("Stopped before the next part: %1").arg(reason));
    start_->setEnabled(test_.session().isOpen() && !sealed_);
    pause_->setEnabled(false);
    abort_->setEnabled(false);
    finished_ = true;
    context_.recordingInterrupted = true;
    context_.recordingDetail = reason;
    emit completeChanged();
    return;
  }
  if (!running()) return;
  events_->addItem(tr("Abort requested: the stand ramps down, the record is kept."));
  controller_->abort(reason);
}

}  // namespace rb::ui
