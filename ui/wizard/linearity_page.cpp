#include "wizard/linearity_page.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QRegularExpression>
#include <algorithm>
#include <cmath>

#include "common/retranslate.h"
#include "program/program_eval.h"
#include "wizard/run_controller.h"

namespace rb::ui {

std::vector<double> parseNumberList(const QString& text) {
  std::vector<double> out;
  const QStringList parts = text.split(QRegularExpression("[,;\\s]+"), Qt::SkipEmptyParts);
  for (const QString& part : parts) {
    bool ok = false;
    const double value = part.toDouble(&ok);
    if (!ok || value <= 0) return {};
    out.push_back(value);
  }
  return out;
}

LinearityPage::LinearityPage(TestContext& context, hw::TestLifecycle& test, QWidget* parent)
    : WizardPage(context, parent), test_(test), controller_(std::make_unique<RunController>(test)) {
  retranslate(this, [this] {
    setTitle(tr("Linearity"));
    setSubTitle(
        tr("Stage 1: harmonic motion over a grid of periods and amplitudes. The gain K "
           "= |Y|/|X| of each point from a least-squares sine fit; the channel is linear "
           "when every |K − 1| is within the tolerance."));
  });
  auto* box = withTitle(new QGroupBox, [] { return tr("Grid"); });
  auto* form = new QFormLayout(box);
  periods_ = new QLineEdit("3, 5, 7, 10");
  periods_->setObjectName("periods");
  amplitudes_ = new QLineEdit("2, 5, 10");
  amplitudes_->setObjectName("amplitudes");
  cycles_ = new QSpinBox;
  cycles_->setRange(2, 100);
  cycles_->setValue(8);
  tolerance_ = new QDoubleSpinBox;
  tolerance_->setRange(0.0001, 0.5);
  tolerance_->setDecimals(4);
  tolerance_->setValue(0.01);
  skip_ = withText(new QCheckBox,
                   [] { return tr("Skip stage 1 (stated as a deviation in the protocol)"); });
  skip_->setObjectName("skipLinearity");
  connect(skip_, &QCheckBox::toggled, this, &QWizardPage::completeChanged);
  run_ = withText(new QPushButton, [] { return tr("&Run linearity"); });
  run_->setObjectName("runLinearity");
  connect(run_, &QPushButton::clicked, this, &LinearityPage::run);
  stop_ = withText(new QPushButton, [] { return tr("&Stop"); });
  stop_->setObjectName("stopLinearity");
  stop_->setEnabled(false);
  connect(stop_, &QPushButton::clicked, this,
          [this] { abort(tr("the linearity grid was stopped by the operator")); });
  progress_ = new QProgressBar;
  progress_->setObjectName("linearityProgress");
  progress_->setRange(0, 1);
  progress_->setValue(0);
  eta_ = new QLabel;
  eta_->setObjectName("linearityEta");
  auto* periodsLabel = boundLabel([] { return tr("Periods, s"); });
  auto* amplitudesLabel = boundLabel([] { return tr("Amplitudes, °"); });
  form->addRow(periodsLabel, periods_);
  form->addRow(amplitudesLabel, amplitudes_);
  form->addRow(boundLabel([] { return tr("Cycles per point"); }), cycles_);
  form->addRow(boundLabel([] { return tr("Tolerance on |K − 1|"); }), tolerance_);
  form->addRow(skip_);
  form->addRow(runRow(run_, stop_, progress_));
  form->addRow(eta_);
  require(periodsLabel, periods_);
  require(amplitudesLabel, amplitudes_);
  grid_ = new QTableWidget;
  grid_->setObjectName("kTable");
  grid_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  grid_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  // The table's headers and tooltips follow the language, redrawn from the points held.
  retranslate(grid_, "table", [this] {
    if (!points_.empty() || !pending_.empty()) showTable();
  });
  summary_ = new QLabel;
  summary_->setObjectName("linearitySummary");
  summary_->setWordWrap(true);
  chart_ = new LinearityChart;
  live_ = new StripChart;
  live_->setLabels([] { return tr("time, s"); }, [] { return tr("angle, °"); });
  live_->addChannel([] { return tr("stand x"); }, QColor(31, 119, 180));
  live_->addChannel([] { return tr("sensor y"); }, QColor(255, 127, 14));
  layOutRecordingStep(box, grid_, summary_, chart_, live_);
  connectController();
}

void LinearityPage::setGrid(const QString& periods, const QString& amplitudes, int cycles) {
  periods_->setText(periods);
  amplitudes_->setText(amplitudes);
  cycles_->setValue(cycles);
}

bool LinearityPage::isComplete() const {
  return !running_ && (skip_->isChecked() || done_);
}

bool LinearityPage::validatePage() {
  context_.linearitySkipped = skip_->isChecked() && !done_;
  if (context_.linearitySkipped) {
    context_.linearity = {};
    return true;
  }
  if (!done_) {
    showProblem(tr("Run the linearity grid, or skip stage 1."));
    return false;
  }
  return true;
}

bool LinearityPage::parseGrid(std::vector<GridPoint>& grid) {
  const QString missing = missingMessage();
  if (!missing.isEmpty()) {
    showProblem(missing);
    return false;
  }
  const auto periods = parseNumberList(periods_->text());
  const auto amplitudes = parseNumberList(amplitudes_->text());
  if (periods.empty() || amplitudes.empty()) {
    showProblem(tr("Periods and amplitudes must be lists of positive numbers, e.g. 3, 5, 7, 10."));
    return false;
  }
  grid.clear();
  for (double a : amplitudes) {
    for (double t : periods) grid.push_back({t, a});
  }
  return true;
}

// The same motion as makeHarmonicProgram's (a ramp of one period at each end), so that what
// passes here is what the point's program will be refused for, never halfway through the grid.
QString LinearityPage::gridProblem(const std::vector<GridPoint>& grid) const {
  const auto limits = context_.program ? context_.program->limits : program::StandLimits{};
  for (const GridPoint& g : grid) {
    program::StandProgram p;
    p.harmonics = {{1.0 / g.period_s, g.amplitude_deg, 0.0}};
    p.duration_s = pointDuration_s(g);
    p.ramp_s = g.period_s;
    const program::MotionPeaks peaks = program::programPeaks(p);
    const double f = 1.0 / g.period_s;
    if (f < limits.minFrequency_hz || f > limits.maxFrequency_hz)
      return tr("The grid point T = %1 s, A = ±%2° lies outside the stand's frequency band "
                "%3–%4 Hz. Nothing was run.")
          .arg(g.period_s)
          .arg(g.amplitude_deg)
          .arg(limits.minFrequency_hz)
          .arg(limits.maxFrequency_hz);
    // A hair over the limit is within the limit (the peak search is numeric).
    const struct {
      double need, limit;
      const char* text;
    } checks[] = {
        {peaks.angle_deg, limits.maxAngle_deg,
         QT_TR_NOOP("The grid point T = %1 s, A = ±%2° needs ±%3° of angle; the stand allows "
                    "±%4°. Nothing was run.")},
        {peaks.rate_dps, limits.maxRate_dps,
         QT_TR_NOOP("The grid point T = %1 s, A = ±%2° needs %3°/s of rate; the stand allows "
                    "%4°/s. Nothing was run.")},
        {peaks.acc_dps2, limits.maxAcc_dps2,
         QT_TR_NOOP("The grid point T = %1 s, A = ±%2° needs %3°/s² of acceleration; the stand "
                    "allows %4°/s². Nothing was run.")}};
    for (const auto& c : checks) {
      if (c.need <= c.limit * (1 + 1e-9)) continue;
      const QLocale l;  // decimals as the interface writes them (0,6 in Russian)
      return tr(c.text).arg(l.toString(g.period_s), l.toString(g.amplitude_deg),
                            l.toString(c.need, 'f', 1), l.toString(c.limit));
    }
  }
  return {};
}

double LinearityPage::pointDuration_s(const GridPoint& point) const {
  return point.period_s * cycles_->value() + 2.0 * point.period_s;
}

// Points done of the grid, and the device time the remaining ones take, in host time.
void LinearityPage::showProgress() {
  progress_->setRange(0, static_cast<int>(std::max<std::size_t>(gridSize_, 1)));
  progress_->setValue(static_cast<int>(points_.size()));
  if (!running_) {
    eta_->clear();
    return;
  }
  double left = 0;
  for (const GridPoint& g : pending_) left += pointDuration_s(g);
  const double speed = context_.connections.simulated() ? context_.connections.speed : 1.0;
  const int seconds = static_cast<int>(std::ceil(left / std::max(speed, 1e-9)));
  eta_->setText(tr("Point %1 of %2; about %3:%4 left")
                    .arg(std::min(points_.size() + 1, gridSize_))
                    .arg(gridSize_)
                    .arg(seconds / 60)
                    .arg(seconds % 60, 2, 10, QLatin1Char('0')));
}

void LinearityPage::run() {
  if (running_ || !parseGrid(pending_)) return;
  if (const QString problem = gridProblem(pending_); !problem.isEmpty()) {
    pending_.clear();
    showProblem(problem);
    return;
  }
  showProblem({});
  gridSize_ = pending_.size();
  points_.clear();
  done_ = false;
  stopRequested_ = false;
  running_ = true;
  run_->setEnabled(false);
  stop_->setEnabled(true);
  emit completeChanged();
  showTable();
  runNext();
}

}  // namespace rb::ui
