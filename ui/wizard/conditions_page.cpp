#include "wizard/conditions_page.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QRadioButton>
#include <QVBoxLayout>

#include "common/background.h"
#include "common/widgets.h"
#include "dsp/error.h"
#include "io/csv_reader.h"
#include "plots/plot_tools.h"
#include "program/roll_response.h"

namespace rb::ui {

ConditionsPage::ConditionsPage(TestContext& context, hw::TestLifecycle& test, QWidget* parent)
    : WizardPage(context, parent), test_(test) {
  retranslate(this, [this] {
    setTitle(tr("Operating conditions"));
    setSubTitle(
        tr("The ship roll the stand is to reproduce: load a field record, measure it now "
           "with the connected sensor, or model it from a sea state and the ship."));
  });
  amplitude_ = new SpectrumPlot;
  amplitude_->setObjectName("amplitudePlot");
  amplitude_->setLabels([] { return tr("frequency, Hz"); }, [] { return tr("amplitude, °"); });
  psd_ = new SpectrumPlot;
  psd_->setObjectName("psdPlot");
  psd_->setLabels([] { return tr("frequency, Hz"); }, [] { return tr("PSD, °²/Hz"); });
  psd_->setLogY(true);
  figures_ = new QLabel;
  figures_->setObjectName("figures");
  figures_->setWordWrap(true);  // a long Russian line made the wizard 1093 px wide
  figures_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* plots = new QHBoxLayout;
  plots->addWidget(withToolbar(amplitude_));
  plots->addWidget(withToolbar(psd_));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildSources());
  layout->addLayout(plots, 1);
  layout->addWidget(figures_);
  layout->addWidget(buildLeverArms());
  addProblemLine();
}

QWidget* ConditionsPage::buildSources() {
  auto* box = withTitle(new QGroupBox, [] { return tr("Source"); });
  auto* grid = new QHBoxLayout(box);
  auto* choices = new QVBoxLayout;
  source_ = new QButtonGroup(this);
  const std::function<QString()> names[] = {[] { return tr("&Field record (CSV)"); },
                                            [] { return tr("&Measure now with the sensor"); },
                                            [] { return tr("Sea &model"); }};
  for (int i = 0; i < 3; ++i) {
    auto* radio = withText(new QRadioButton, names[i]);
    source_->addButton(radio, i);
    choices->addWidget(radio);
  }
  source_->button(FieldRecord)->setChecked(true);
  auto* record = new QFormLayout;
  path_ = new QLineEdit;
  path_->setObjectName("recordPath");
  auto* browse = withText(new QPushButton, [] { return tr("Browse…"); });
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Field record"), path_->text(),
                                                      tr("Records (*.csv *.txt);;All files (*)"));
    if (!file.isEmpty()) setFieldRecord(file, column_->text());
  });
  auto* pathRow = new QHBoxLayout;
  pathRow->addWidget(path_);
  pathRow->addWidget(browse);
  column_ = new QLineEdit("roll_deg");
  measureDuration_ = makeSpin(10, 3600, 120, 0, [] { return tr(" s"); });
  record->addRow(boundLabel([] { return tr("File"); }), pathRow);
  record->addRow(boundLabel([] { return tr("Angle column"); }), column_);
  record->addRow(boundLabel([] { return tr("Measure for"); }), measureDuration_);
  compute_ = withText(new QPushButton, [] { return tr("&Compute spectrum"); });
  compute_->setObjectName("computeSpectrum");
  connect(compute_, &QPushButton::clicked, this, &ConditionsPage::compute);
  grid->addLayout(choices);
  grid->addLayout(record, 2);
  grid->addWidget(buildModel(), 2);
  grid->addWidget(compute_, 0, Qt::AlignBottom);
  return box;
}

QWidget* ConditionsPage::buildModel() {
  auto* widget = new QWidget;
  auto* form = new QFormLayout(widget);
  form->setContentsMargins(0, 0, 0, 0);
  seaModel_ = new QComboBox;
  seaModel_->addItem(QString(), static_cast<int>(program::SeaModel::Jonswap));
  seaModel_->addItem(QString(), static_cast<int>(program::SeaModel::PiersonMoskowitz));
  bindItems(seaModel_, [] { return QStringList{tr("JONSWAP"), tr("Pierson–Moskowitz (ITTC)")}; });
  hs_ = makeSpin(0.1, 20, 2.0, 2, [] { return tr(" m"); });
  tp_ = makeSpin(2, 25, 9.0, 1, [] { return tr(" s"); });
  gamma_ = makeSpin(1, 10, 3.3, 1, QString());
  rollPeriod_ = makeSpin(2, 40, 14.7, 1, [] { return tr(" s"); });
  damping_ = makeSpin(0.01, 0.9, 0.08, 3, QString());
  form->addRow(boundLabel([] { return tr("Sea spectrum"); }), seaModel_);
  form->addRow(boundLabel([] { return tr("Hs"); }), hs_);
  form->addRow(boundLabel([] { return tr("Tp"); }), tp_);
  form->addRow(boundLabel([] { return tr("γ"); }), gamma_);
  form->addRow(boundLabel([] { return tr("Roll period"); }), rollPeriod_);
  form->addRow(boundLabel([] { return tr("Roll damping ζ"); }), damping_);
  return widget;
}

void ConditionsPage::setFieldRecord(const QString& path, const QString& column) {
  path_->setText(path);
  column_->setText(column);
  setSource(FieldRecord);
}

void ConditionsPage::setSource(Source source) {
  source_->button(source)->setChecked(true);
}

bool ConditionsPage::isComplete() const {
  return !busy_ && context_.conditions.has_value();
}

bool ConditionsPage::validatePage() {
  if (!context_.conditions) {
    showProblem(tr("Compute the spectrum of the operating conditions first."));
    return false;
  }
  return collectLeverArms();
}

void ConditionsPage::compute() {
  showProblem({});
  switch (source_->checkedId()) {
    case FieldRecord:
      computeRecord();
      break;
    case MeasureNow:
      measureNow();
      break;
    default:
      computeModel();
      break;
  }
}

// The spectrum of a field record, or why the file cannot give one, naming it.
program::RecordSpectrum ConditionsPage::recordSpectrum(const dsp::TimedSeries& record,
                                                       const QString& file) {
  constexpr std::size_t kMinimum = 16;  // analyzeRecordSpectrum's
  if (record.size() < kMinimum)
    throw Error(tr("The field record %1 holds %2 samples; its spectrum needs at least %3.")
                    .arg(file)
                    .arg(record.size())
                    .arg(kMinimum)
                    .toStdString());
  try {
    return program::analyzeRecordSpectrum(record);
  } catch (const std::exception& e) {
    throw Error(
        tr("The field record %1 cannot be analysed: %2").arg(file, userMessage(e)).toStdString());
  }
}

void ConditionsPage::computeRecord() {
  const QString path = path_->text().trimmed();
  if (path.isEmpty()) {
    showProblem(tr("Choose the field record file."));
    return;
  }
  busy_ = true;
  compute_->setEnabled(false);
  emit completeChanged();
  io::CsvOptions options;
  options.valueColumn = column_->text().trimmed().toStdString();
  runInBackground(
      this,
      [path, options] {
        const io::AngleRecord record = io::readAngleRecord(path.toStdString(), options);
        OperatingConditions c;
        c.source = QFileInfo(path).fileName();
        c.spectrum = recordSpectrum(record.series, c.source);
        c.record = record.series;
        return c;
      },
      [this](OperatingConditions c) { show(std::move(c)); },
      [this](const QString& error) {
        busy_ = false;
        compute_->setEnabled(true);
        showProblem(error);
        emit failed(tr("Field record"), error);
        emit completeChanged();
      });
}

void ConditionsPage::computeModel() {
  program::SeaState sea;
  sea.model = static_cast<program::SeaModel>(seaModel_->currentData().toInt());
  sea.significantHeight_m = hs_->value();
  sea.peakPeriod_s = tp_->value();
  sea.gamma = gamma_->value();
  program::RollModel roll;
  roll.naturalPeriod_s = rollPeriod_->value();
  roll.dampingRatio = damping_->value();
  attempt(tr("Sea model"), [&] {
    OperatingConditions c;
    const QLocale locale;
    c.source = tr("%1, Hs %2 m, Tp %3 s; roll period %4 s, damping %5")
                   .arg(seaModel_->currentText(), locale.toString(sea.significantHeight_m),
                        locale.toString(sea.peakPeriod_s), locale.toString(roll.naturalPeriod_s),
                        locale.toString(roll.dampingRatio));
    c.spectrum.psd = program::rollSpectrum(program::SeaSpectrum(sea), roll);
    const double df = c.spectrum.psd.step_hz();
    for (double g : c.spectrum.psd.density)
      c.spectrum.amplitude_deg.push_back(std::sqrt(2 * g * df));
    program::fillSpectrumFigures(c.spectrum, 0.95);
    show(std::move(c));
  });
}

}  // namespace rb::ui
