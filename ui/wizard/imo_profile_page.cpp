#include "wizard/imo_profile_page.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QRegularExpression>
#include <array>
#include <cmath>

#include "common/background.h"
#include "common/widgets.h"
#include "dsp/error.h"
#include "json/imo_profile_json.h"
#include "recorder/test_lifecycle.h"
#include "wizard/stand_limits_box.h"

namespace rb::ui {

namespace {

QLineEdit* listEdit(const char* name) {
  auto* edit = new QLineEdit;
  edit->setObjectName(QString::fromLatin1(name));
  return edit;
}

QDoubleSpinBox* spin(const char* name, double lo, double hi, int decimals,
                     std::function<QString()> suffix) {
  auto* s = makeSpin(lo, hi, lo, decimals, std::move(suffix));
  s->setObjectName(QString::fromLatin1(name));
  return s;
}

// Numbers written with a decimal point, separated by commas, semicolons or spaces.
QString listText(const std::vector<double>& values) {
  QStringList parts;
  for (double v : values) parts << QString::number(v, 'g', 6);
  return parts.join(", ");
}

std::optional<std::vector<double>> parseList(const QString& text) {
  std::vector<double> out;
  for (const QString& part : text.split(QRegularExpression("[,;\\s]+"), Qt::SkipEmptyParts)) {
    bool ok = false;
    const double v = part.toDouble(&ok);
    if (!ok || !std::isfinite(v)) return std::nullopt;
    out.push_back(v);
  }
  return out;
}

}  // namespace

ImoProfilePage::ImoProfilePage(TestContext& context, hw::TestLifecycle& test, QWidget* parent)
    : WizardPage(context, parent), test_(test) {
  retranslate(this, [this] {
    setTitle(tr("IMO MSC.363(92) profile"));
    setSubTitle(
        tr("The type test of an electronic inclinometer (imo-msc363): static heel, regular "
           "roll and irregular roll, the instrument's HRM readings against the stand. The "
           "defaults are RollBench's; set them from the laboratory's copy of the standard."));
  });
  plan_ = new QLabel;
  plan_->setObjectName("imoPlan");
  plan_->setWordWrap(true);
  auto* left = new QVBoxLayout;
  left->addWidget(buildStatic());
  left->addWidget(buildRegular());
  limits_ = new StandLimitsBox;  // its spin boxes update the plan with the others below
  left->addWidget(limits_);
  left->addStretch(1);
  auto* right = new QVBoxLayout;
  right->addWidget(buildIrregular());
  right->addWidget(buildEvaluation());
  right->addWidget(plan_);
  right->addStretch(1);
  layOutColumns(left, 1, right, 1);
  for (auto* edit : findChildren<QLineEdit*>())
    connect(edit, &QLineEdit::textChanged, this, &ImoProfilePage::updatePlan);
  for (auto* s : findChildren<QDoubleSpinBox*>())
    connect(s, &QDoubleSpinBox::valueChanged, this, &ImoProfilePage::updatePlan);
  connect(rollCycles_, &QSpinBox::valueChanged, this, &ImoProfilePage::updatePlan);
}

QWidget* ImoProfilePage::buildStatic() {
  auto* box = withTitle(new QGroupBox, [] { return tr("Static heel"); });
  auto* form = new QFormLayout(box);
  heelSteps_ = listEdit("imoHeelSteps");
  bindToolTip(heelSteps_, [] { return tr("Heel angles in degrees, e.g. 5, 10, -5, -10, 0"); });
  heelTransition_ = spin("imoHeelTransition", 0, 600, 1, [] { return tr(" s"); });
  heelSettle_ = spin("imoHeelSettle", 0, 600, 1, [] { return tr(" s"); });
  heelHold_ = spin("imoHeelHold", 0, 600, 1, [] { return tr(" s"); });
  form->addRow(boundLabel([] { return tr("Heel steps, °"); }), heelSteps_);
  form->addRow(boundLabel([] { return tr("Transition"); }), heelTransition_);
  form->addRow(boundLabel([] { return tr("Settling"); }), heelSettle_);
  form->addRow(boundLabel([] { return tr("Reading hold"); }), heelHold_);
  return box;
}

QWidget* ImoProfilePage::buildRegular() {
  auto* box = withTitle(new QGroupBox, [] { return tr("Regular roll"); });
  auto* form = new QFormLayout(box);
  rollPeriods_ = listEdit("imoRollPeriods");
  rollAmplitudes_ = listEdit("imoRollAmplitudes");
  bindToolTip(rollPeriods_, [] { return tr("Roll periods in seconds, e.g. 4, 8, 12"); });
  bindToolTip(rollAmplitudes_, [] { return tr("Roll amplitudes in degrees, e.g. 2, 5, 10, 15"); });
  rollCycles_ = new QSpinBox;
  rollCycles_->setObjectName("imoRollCycles");
  rollCycles_->setRange(0, 1000);
  rollRest_ = spin("imoRollRest", 0, 600, 1, [] { return tr(" s"); });
  form->addRow(boundLabel([] { return tr("Roll periods, s"); }), rollPeriods_);
  form->addRow(boundLabel([] { return tr("Roll amplitudes, °"); }), rollAmplitudes_);
  form->addRow(boundLabel([] { return tr("Steady cycles"); }), rollCycles_);
  form->addRow(boundLabel([] { return tr("Rest between runs"); }), rollRest_);
  return box;
}

QWidget* ImoProfilePage::buildIrregular() {
  auto* box = withTitle(new QGroupBox, [] { return tr("Irregular roll"); });
  auto* form = new QFormLayout(box);
  irregularDuration_ = spin("imoIrregularDuration", 0, 7200, 0, [] { return tr(" s"); });
  irregularRms_ = spin("imoIrregularRms", 0, 30, 2, [] { return QStringLiteral(" °"); });
  bindToolTip(irregularRms_, [] {
    return tr("The operating conditions' spectrum scaled to this RMS roll; 0 keeps its level");
  });
  form->addRow(boundLabel([] { return tr("Duration"); }), irregularDuration_);
  form->addRow(boundLabel([] { return tr("RMS roll"); }), irregularRms_);
  return box;
}

QWidget* ImoProfilePage::buildEvaluation() {
  auto* box = withTitle(new QGroupBox, [] { return tr("Limits and decision"); });
  auto* form = new QFormLayout(box);
  angleShare_ = spin("imoAngleShare", 0, 100, 1, [] { return QStringLiteral(" %"); });
  angleFloor_ = spin("imoAngleFloor", 0, 10, 2, [] { return QStringLiteral(" °"); });
  timeShare_ = spin("imoTimeShare", 0, 100, 1, [] { return QStringLiteral(" %"); });
  timeFloor_ = spin("imoTimeFloor", 0, 10, 2, [] { return tr(" s"); });
  rule_ = new QComboBox;
  rule_->setObjectName("imoDecisionRule");
  rule_->addItem(QString(), static_cast<int>(dsp::DecisionRule::Guarded));
  rule_->addItem(QString(), static_cast<int>(dsp::DecisionRule::Simple));
  bindItems(rule_, [] {
    return QStringList{tr("guarded acceptance (ILAC-G8)"), tr("simple acceptance")};
  });
  auto* angle = new QHBoxLayout;
  angle->addWidget(angleShare_);
  angle->addWidget(angleFloor_);
  auto* time = new QHBoxLayout;
  time->addWidget(timeShare_);
  time->addWidget(timeFloor_);
  form->addRow(boundLabel([] { return tr("Angle limit: % of reading, at least"); }), angle);
  form->addRow(boundLabel([] { return tr("Time limit: % of reading, at least"); }), time);
  form->addRow(boundLabel([] { return tr("Decision rule"); }), rule_);
  return box;
}

void ImoProfilePage::show(const program::ImoProfileParams& p) {
  filling_ = true;
  heelSteps_->setText(listText(p.heelSteps_deg));
  heelTransition_->setValue(p.heelTransition_s);
  heelSettle_->setValue(p.heelSettle_s);
  heelHold_->setValue(p.heelHold_s);
  rollPeriods_->setText(listText(p.rollPeriods_s));
  rollAmplitudes_->setText(listText(p.rollAmplitudes_deg));
  rollCycles_->setValue(p.rollCycles);
  rollRest_->setValue(p.rollRest_s);
  irregularDuration_->setValue(p.irregularDuration_s);
  irregularRms_->setValue(p.irregularRms_deg);
  angleShare_->setValue(100.0 * p.angleShare);
  angleFloor_->setValue(p.angleFloor_deg);
  timeShare_->setValue(100.0 * p.timeShare);
  timeFloor_->setValue(p.timeFloor_s);
  rule_->setCurrentIndex(rule_->findData(static_cast<int>(p.rule)));
  filling_ = false;
  updatePlan();
}

// The static and regular programs are short waveforms, cheap enough to make at each edit.
void ImoProfilePage::updatePlan() {
  if (filling_) return;
  program::ImoProfileParams p = context_.imo.value_or(program::ImoProfileParams{});
  if (!read(p, false)) {
    plan_->clear();
    return;
  }
  try {
    const program::StandLimits limits = limits_->limits();
    const std::array<double, 3> d{program::imoStaticProgram(p, limits).program.duration_s,
                                  program::imoRegularProgram(p, limits).program.duration_s,
                                  p.irregularDuration_s};
    const double speed = context_.connections.simulated() ? context_.connections.speed : 1.0;
    bindText(plan_, [d, speed] {
      const QLocale l;
      const double total = d[0] + d[1] + d[2];
      return tr("Stand time: static heel %1 s, regular roll %2 s, irregular roll %3 s; %4 min "
                "in all (about %5 min at %6×).")
          .arg(l.toString(d[0], 'f', 0), l.toString(d[1], 'f', 0), l.toString(d[2], 'f', 0),
               l.toString(total / 60, 'f', 1), l.toString(total / 60 / speed, 'f', 1),
               l.toString(speed));
    });
  } catch (const std::exception& e) {
    bindText(plan_, [why = userMessage(e)] { return tr("Not a profile yet: %1").arg(why); });
  }
}

void ImoProfilePage::initializePage() {
  if (!context_.imo) context_.imo = program::ImoProfileParams{};
  show(*context_.imo);
  showProblem({});
}

bool ImoProfilePage::read(program::ImoProfileParams& p, bool report) {
  const struct {
    QLineEdit* edit;
    std::vector<double>* values;
    QString name;
  } lists[] = {{heelSteps_, &p.heelSteps_deg, tr("Heel steps")},
               {rollPeriods_, &p.rollPeriods_s, tr("Roll periods")},
               {rollAmplitudes_, &p.rollAmplitudes_deg, tr("Roll amplitudes")}};
  for (const auto& list : lists) {
    const auto values = parseList(list.edit->text());
    if (!values) {
      if (report)
        showProblem(tr("%1: \"%2\" is not a list of numbers (e.g. 5, 10, -5).")
                        .arg(list.name, list.edit->text()));
      return false;
    }
    *list.values = *values;
  }
  p.heelTransition_s = heelTransition_->value();
  p.heelSettle_s = heelSettle_->value();
  p.heelHold_s = heelHold_->value();
  p.rollCycles = rollCycles_->value();
  p.rollRest_s = rollRest_->value();
  p.irregularDuration_s = irregularDuration_->value();
  p.irregularRms_deg = irregularRms_->value();
  p.angleShare = angleShare_->value() / 100.0;
  p.angleFloor_deg = angleFloor_->value();
  p.timeShare = timeShare_->value() / 100.0;
  p.timeFloor_s = timeFloor_->value();
  p.rule = static_cast<dsp::DecisionRule>(rule_->currentData().toInt());
  return true;
}

bool ImoProfilePage::validatePage() {
  if (built_) {
    built_ = false;  // the wizard moving on after the runs were built
    return true;
  }
  if (busy_) return false;
  // The evaluation's parameters not on the page keep their values.
  program::ImoProfileParams p = context_.imo.value_or(program::ImoProfileParams{});
  if (!read(p)) return false;
  try {
    program::checkImoParams(p);
  } catch (const std::exception& e) {
    showProblem(tr("The profile's parameters: %1").arg(userMessage(e)));
    return false;
  }
  if (!context_.conditions) {
    showProblem(tr("The irregular roll needs the operating conditions' spectrum."));
    return false;
  }
  build(p);
  return false;  // the wizard moves on once the runs are built
}

void ImoProfilePage::build(const program::ImoProfileParams& p) {
  busy_ = true;
  showProblem(tr("Building the profile's stand programs…"));
  emit completeChanged();
  const dsp::Spectrum psd = context_.conditions->spectrum.psd;
  const program::StandLimits limits = limits_->limits();
  runInBackground(
      this,
      [p, psd, limits] {
        std::vector<ProfileRun> runs;
        runs.push_back({program::imoStaticProgram(p, limits).program, session::RunKind::Other,
                        QString::fromLatin1(session::kImoStaticRun)});
        runs.push_back({program::imoRegularProgram(p, limits).program, session::RunKind::Other,
                        QString::fromLatin1(session::kImoRegularRun)});
        runs.push_back({program::imoIrregularProgram(psd, p, limits, "the operating conditions"),
                        session::RunKind::Dynamic, QString::fromLatin1(session::kImoIrregularRun)});
        return runs;
      },
      [this, p](std::vector<ProfileRun> runs) {
        busy_ = false;
        context_.imo = p;
        context_.imoRuns = std::move(runs);
        context_.metadata.profile = program::kImoProfileName;
        context_.metadata.profileJson = json::imoParamsToJson(p);
        if (test_.session().isOpen()) test_.session().updateMetadata(context_.metadata);
        showProblem({});
        built_ = true;
        emit completeChanged();
        if (wizard()) wizard()->next();
      },
      [this](const QString& error) {
        busy_ = false;
        showProblem(error);
        emit failed(tr("IMO MSC.363(92) profile"), error);
        emit completeChanged();
      });
}

}  // namespace rb::ui
