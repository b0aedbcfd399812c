#include "wizard/linearity_page.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QRegularExpression>
#include <QVBoxLayout>

#include "common/retranslate.h"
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
  auto* periodsLabel = boundLabel([] { return tr("Periods, s"); });
  auto* amplitudesLabel = boundLabel([] { return tr("Amplitudes, °"); });
  form->addRow(periodsLabel, periods_);
  form->addRow(amplitudesLabel, amplitudes_);
  form->addRow(boundLabel([] { return tr("Cycles per point"); }), cycles_);
  form->addRow(boundLabel([] { return tr("Tolerance on |K − 1|"); }), tolerance_);
  form->addRow(skip_);
  form->addRow(run_);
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
  auto* left = new QVBoxLayout;
  left->addWidget(box);
  left->addWidget(grid_, 1);
  left->addWidget(summary_);
  auto* right = new QVBoxLayout;
  right->addWidget(chart_, 3);
  right->addWidget(live_, 2);
  layOutColumns(left, 2, right, 3);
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

void LinearityPage::run() {
  if (running_ || !parseGrid(pending_)) return;
  showProblem({});
  points_.clear();
  done_ = false;
  stopRequested_ = false;
  running_ = true;
  run_->setEnabled(false);
  emit completeChanged();
  showTable();
  runNext();
}

}  // namespace rb::ui
