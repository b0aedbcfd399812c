#include "wizard/program_page.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "common/background.h"
#include "common/widgets.h"
#include "plots/plot_tools.h"
#include "program/waveform_program.h"
#include "wizard/run_controller.h"
#include "wizard/stand_limits_box.h"

namespace rb::ui {

namespace {

struct Synthesis {
  program::StandProgram program;
  program::Prediction prediction;
  std::vector<double> edges;
};

}  // namespace

ProgramPage::ProgramPage(TestContext& context, hw::TestLifecycle& test, QWidget* parent)
    : WizardPage(context, parent), trialRun_(std::make_unique<RunController>(test)) {
  connect(trialRun_.get(), &RunController::finished, this, &ProgramPage::onTrialFinished);
  retranslate(this, [this] {
    setTitle(tr("Stand program"));
    setSubTitle(
        tr("A multisine whose spectrum matches the target in every band, on whole cycles, "
           "within the stand's limits. Edit the harmonics if needed; a trial run "
           "equalises the program to what the stand really does."));
  });
  table_ = new QTableWidget(0, 3);
  table_->setObjectName("harmonics");
  retranslate(table_, "headers", [t = table_] {
    t->setHorizontalHeaderLabels({tr("frequency, Hz"), tr("amplitude, °"), tr("phase, rad")});
  });
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  connect(table_, &QTableWidget::cellChanged, this, &ProgramPage::onTableEdited);
  checks_ = new QListWidget;
  checks_->setObjectName("checks");
  preview_ = new PlotView;
  preview_->setLabels([] { return tr("time, s"); }, [] { return tr("angle, °"); });
  preview_->addLine([] { return tr("program"); }, QColor(31, 119, 180));
  predicted_ = new SpectrumPlot;
  predicted_->setLabels([] { return tr("frequency, Hz"); }, [] { return tr("PSD, °²/Hz"); });
  predicted_->setLogY(true);
  auto* tabs = new QTabWidget;
  tabs->addTab(withToolbar(preview_), QString());
  tabs->addTab(withToolbar(predicted_), QString());
  retranslate(tabs, [tabs] {
    tabs->setTabText(0, tr("Waveform"));
    tabs->setTabText(1, tr("Predicted vs target"));
  });
  auto* right = new QVBoxLayout;
  right->addWidget(tabs, 3);
  right->addWidget(checks_, 1);
  auto* left = new QVBoxLayout;
  left->addWidget(buildOptions());
  limits_ = new StandLimitsBox;
  left->addWidget(limits_);
  left->addWidget(table_, 1);
  layOutColumns(left, 2, right, 3);
}

QWidget* ProgramPage::buildOptions() {
  auto* box = withTitle(new QGroupBox, [] { return tr("Synthesis"); });
  auto* form = new QFormLayout(box);
  kind_ = new QComboBox;
  bindItems(kind_, [] {
    return QStringList{tr("multisine"), tr("waveform (replay the field record)")};
  });
  harmonics_ = new QSpinBox;
  harmonics_->setRange(1, 2000);
  harmonics_->setValue(48);
  duration_ = makeSpin(20, 7200, 900, 0, [] { return tr(" s"); });
  duration_->setObjectName("duration");
  ramp_ = makeSpin(0, 120, 10, 1, [] { return tr(" s"); });
  phases_ = new QComboBox;
  phases_->addItem(QString(), static_cast<int>(program::PhaseMethod::MinimumCrest));
  phases_->addItem(QString(), static_cast<int>(program::PhaseMethod::Random));
  bindItems(phases_, [] { return QStringList{tr("minimum crest factor"), tr("random")}; });
  // Random phases by default: a Gaussian sea's crest factor; the seed goes into the program.
  phases_->setCurrentIndex(phases_->findData(static_cast<int>(program::PhaseMethod::Random)));
  seed_ = new QSpinBox;
  seed_->setRange(1, 1'000'000);
  connect(phases_, &QComboBox::currentIndexChanged, this, [this] {
    seed_->setEnabled(phases_->currentData().toInt() ==
                      static_cast<int>(program::PhaseMethod::Random));
  });
  synthesise_ = withText(new QPushButton, [] { return tr("&Synthesise"); });
  synthesise_->setObjectName("synthesise");
  connect(synthesise_, &QPushButton::clicked, this, &ProgramPage::synthesise);
  trial_ = withText(new QPushButton, [] { return tr("&Trial run and equalise"); });
  trial_->setObjectName("trial");
  connect(trial_, &QPushButton::clicked, this, &ProgramPage::startTrial);
  stopTrial_ = withText(new QPushButton, [] { return tr("Sto&p"); });
  stopTrial_->setObjectName("stopTrial");
  stopTrial_->setEnabled(false);
  connect(stopTrial_, &QPushButton::clicked, this,
          [this] { abortTrial(tr("the trial run was stopped by the operator")); });
  trialProgress_ = new QProgressBar;
  trialProgress_->setObjectName("trialProgress");
  trialProgress_->setRange(0, 1000);
  trialProgress_->setValue(0);
  // The live trial run's share and the host time it still takes (device time / compression).
  connect(trialRun_.get(), &RunController::progressed, this, [this](const hw::RecorderProgress& p) {
    const double share = p.duration_s > 0 ? std::clamp(p.runTime_s / p.duration_s, 0.0, 1.0) : 0;
    const double speed = context_.connections.simulated() ? context_.connections.speed : 1.0;
    const int left = static_cast<int>(std::ceil(std::max(0.0, p.duration_s - p.runTime_s) / speed));
    trialProgress_->setValue(static_cast<int>(1000 * share));
    trialProgress_->setFormat(tr("%p% — about %1:%2 left in this trial run")
                                  .arg(left / 60)
                                  .arg(left % 60, 2, 10, QLatin1Char('0')));
  });
  form->addRow(boundLabel([] { return tr("Program"); }), kind_);
  form->addRow(boundLabel([] { return tr("Harmonics"); }), harmonics_);
  form->addRow(boundLabel([] { return tr("Duration"); }), duration_);
  form->addRow(boundLabel([] { return tr("Ramps"); }), ramp_);
  form->addRow(boundLabel([] { return tr("Phases"); }), phases_);
  form->addRow(boundLabel([] { return tr("Seed"); }), seed_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(synthesise_);
  buttons->addWidget(trial_);
  buttons->addWidget(stopTrial_);
  form->addRow(buttons);
  form->addRow(trialProgress_);
  return box;
}

program::StandLimits ProgramPage::limits() const {
  return limits_->limits();
}

void ProgramPage::initializePage() {
  kind_->setEnabled(context_.conditions && context_.conditions->record.has_value());
  if (!kind_->isEnabled()) kind_->setCurrentIndex(0);
  if (!context_.program && !busy_) synthesise();
}

bool ProgramPage::isComplete() const {
  return !busy_ && context_.program.has_value();
}

bool ProgramPage::validatePage() {
  if (!context_.program) {
    showProblem(tr("Synthesise a program first."));
    return false;
  }
  if (!withinLimits_) {
    showProblem(tr("The program exceeds the stand's limits; lower the amplitudes."));
    return false;
  }
  return true;
}

void ProgramPage::setBusy(bool busy) {
  busy_ = busy;
  synthesise_->setEnabled(!busy);
  trial_->setEnabled(!busy);
  stopTrial_->setEnabled(busy && trialRunning());
  if (!busy) trialProgress_->setFormat(QStringLiteral("%p%"));
  table_->setEnabled(!busy);
  emit completeChanged();
}

void ProgramPage::synthesise() {
  if (!context_.conditions) return;
  showProblem({});
  program::SynthesisOptions options;
  options.harmonics = static_cast<std::size_t>(harmonics_->value());
  options.duration_s = duration_->value();
  options.ramp_s = ramp_->value();
  options.phases = static_cast<program::PhaseMethod>(phases_->currentData().toInt());
  options.seed = static_cast<std::uint64_t>(seed_->value());
  const bool waveform = kind_->currentIndex() == 1;
  const auto conditions = *context_.conditions;
  const program::StandLimits l = limits();
  context_.program.reset();
  equaliser_.reset();
  setBusy(true);
  runInBackground(
      this,
      [conditions, l, options, waveform] {
        Synthesis s;
        if (waveform) {
          program::WaveformOptions w;
          w.duration_s = options.duration_s;
          w.ramp_s = options.ramp_s;
          s.program = program::makeWaveformProgram(*conditions.record, l, w);
        } else {
          program::SynthesisResult r =
              program::synthesizeProgram(conditions.spectrum.psd, l, options);
          s.program = std::move(r.program);
          s.prediction = std::move(r.prediction);
          s.edges = std::move(r.bandEdges_hz);
        }
        return s;
      },
      [this](Synthesis s) {
        context_.bandEdges_hz = s.edges;
        context_.program = s.program;
        showProgram(s.program, s.prediction);
        setBusy(false);
      },
      [this](const QString& error) {
        setBusy(false);
        showProblem(error);
        emit failed(tr("Stand program"), error);
      });
}

}  // namespace rb::ui
