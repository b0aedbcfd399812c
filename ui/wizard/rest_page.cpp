#include "wizard/rest_page.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QJsonArray>

#include "common/retranslate.h"
#include "plots/allan_plot.h"
#include "plots/strip_chart.h"
#include "wizard/run_controller.h"

namespace rb::ui {

RestPage::RestPage(TestContext& context, hw::TestLifecycle& test, QWidget* parent)
    : WizardPage(context, parent), test_(test), controller_(std::make_unique<RunController>(test)) {
  retranslate(this, [this] {
    setTitle(tr("Sensor at rest"));
    setSubTitle(
        tr("Optional, before stage 1: the stand holds still at 0° while the sensor is recorded. "
           "Its Allan deviation gives the noise terms (IEEE Std 952), and its slow wander enters "
           "the uncertainty budget of σ."));
  });
  auto* box = withTitle(new QGroupBox, [] { return tr("Rest record"); });
  auto* form = new QFormLayout(box);
  duration_ = new QDoubleSpinBox;
  duration_->setObjectName("restDuration");
  duration_->setRange(0.5, 480);
  duration_->setDecimals(1);
  duration_->setValue(10);
  skip_ = withText(new QCheckBox, [] { return tr("Skip the rest step"); });
  skip_->setObjectName("skipRest");
  connect(skip_, &QCheckBox::toggled, this, &QWizardPage::completeChanged);
  run_ = withText(new QPushButton, [] { return tr("&Record at rest"); });
  run_->setObjectName("runRest");
  connect(run_, &QPushButton::clicked, this, &RestPage::run);
  stop_ = withText(new QPushButton, [] { return tr("&Stop"); });
  stop_->setObjectName("stopRest");
  stop_->setEnabled(false);
  connect(stop_, &QPushButton::clicked, this,
          [this] { abort(tr("the rest record was stopped by the operator")); });
  progress_ = new QProgressBar;
  progress_->setObjectName("restProgress");
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setTextVisible(false);
  form->addRow(boundLabel([] { return tr("Duration, min (device time)"); }), duration_);
  form->addRow(skip_);
  form->addRow(runRow(run_, stop_, progress_));
  table_ = new QTableWidget(0, 3);
  table_->setObjectName("noiseTable");
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->setVisible(false);
  retranslate(table_, "table", [this] { showTable(); });
  summary_ = new QLabel;
  summary_->setObjectName("restSummary");
  summary_->setWordWrap(true);
  plot_ = new AllanPlot;
  live_ = new StripChart;
  live_->setLabels([] { return tr("time, s"); }, [] { return tr("angle, °"); });
  live_->addChannel([] { return tr("sensor y"); }, QColor(255, 127, 14));
  layOutRecordingStep(box, table_, summary_, plot_, live_);
  connectController();
}

bool RestPage::isComplete() const {
  return !busy() && (skip_->isChecked() || done_);
}

bool RestPage::validatePage() {
  if (skip_->isChecked() || done_) return true;
  showProblem(tr("Record the sensor at rest, or skip the rest step."));
  return false;
}

// The figures with their units: the fitted terms, the lowest deviation, the record.
void RestPage::showTable() {
  table_->setHorizontalHeaderLabels({tr("Noise term"), tr("Value"), tr("Unit")});
  table_->setRowCount(0);
  if (result_.isEmpty()) return;
  const QLocale l;
  const QJsonObject noise = result_["noise"].toObject();
  auto row = [&](const QString& name, const QString& value, const QString& unit) {
    const int r = table_->rowCount();
    table_->insertRow(r);
    table_->setItem(r, 0, new QTableWidgetItem(name));
    table_->setItem(r, 1, new QTableWidgetItem(value));
    table_->setItem(r, 2, new QTableWidgetItem(unit));
  };
  auto term = [&](const char* key) {
    const QJsonObject t = noise[key].toObject();
    return t.isEmpty() ? tr("not supported by the data")
                       : l.toString(t["value"].toDouble(), 'g', 4);
  };
  row(tr("White angle noise N (slope −½)"), term("white_noise"), tr("°·s^½"));
  row(tr("Bias instability B (slope 0)"), term("bias_instability"), tr("°"));
  if (noise["bias_instability"].isObject())
    row(tr("τ of the lowest deviation"),
        l.toString(noise["bias_instability"].toObject()["tau_s"].toDouble(), 'g', 4), tr("s"));
  row(tr("Random walk K (slope +½)"), term("random_walk"), tr("°/s^½"));
  row(tr("Lowest Allan deviation"),
      l.toString(noise["minimum_deviation"].toObject()["sigma"].toDouble(), 'g', 4), tr("°"));
  const double rate = result_["rate_hz"].toDouble();
  const double samples = result_["input"].toObject()["samples"].toDouble();
  row(tr("Record"), l.toString(rate > 0 ? samples / rate : 0.0, 'f', 1), tr("s"));
  row(tr("Sample rate"), l.toString(rate, 'g', 5), tr("Hz"));
}

}  // namespace rb::ui
