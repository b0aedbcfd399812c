// The conditions page's lever arms: the sensor's height above the roll axis on the stand and on
// the ship, each optional, checked as the CLI checks them (session::validLeverArm, +-100 m).
#include <QGroupBox>
#include <QHBoxLayout>

#include "common/retranslate.h"
#include "common/widgets.h"
#include "recorder/test_lifecycle.h"
#include "session/session_prediction.h"
#include "wizard/conditions_page.h"

namespace rb::ui {
namespace {

QLineEdit* leverField(const char* name) {
  auto* edit = new QLineEdit;
  edit->setObjectName(name);
  edit->setMaximumWidth(120);
  retranslate(edit, "placeholder",
              [edit] { edit->setPlaceholderText(ConditionsPage::tr("not given")); });
  return edit;
}

QString shown(const std::optional<double>& v) {
  return v ? QLocale().toString(*v) : QString();
}

}  // namespace

QWidget* ConditionsPage::buildLeverArms() {
  auto* box = withTitle(new QGroupBox,
                        [] { return tr("Lever arm: the sensor's height above the roll axis"); });
  auto* row = new QHBoxLayout(box);
  standLever_ = leverField("standLeverArm");
  shipLever_ = leverField("shipLeverArm");
  standLever_->setText(shown(context_.metadata.standLeverArm_m));
  shipLever_->setText(shown(context_.metadata.shipLeverArm_m));
  row->addWidget(boundLabel([] { return tr("on the stand, m"); }));
  row->addWidget(standLever_);
  row->addSpacing(16);
  row->addWidget(boundLabel([] { return tr("on the ship, m"); }));
  row->addWidget(shipLever_);
  auto* note = boundLabel(
      [] { return tr("(both given: the prediction moves H from the one to the other)"); });
  note->setWordWrap(true);
  row->addWidget(note, 1);
  return box;
}

void ConditionsPage::setLeverArms(const QString& stand_m, const QString& ship_m) {
  standLever_->setText(stand_m);
  shipLever_->setText(ship_m);
}

bool ConditionsPage::collectLeverArms() {
  std::optional<double> heights[2];
  QLineEdit* fields[2] = {standLever_, shipLever_};
  for (int i = 0; i < 2; ++i) {
    const QString text = fields[i]->text().trimmed();
    if (text.isEmpty()) continue;
    bool ok = false;
    double v = QLocale().toDouble(text, &ok);
    if (!ok) v = text.toDouble(&ok);  // a point where the locale writes a comma
    if (!ok || !session::validLeverArm(v)) {
      showProblem(tr("The lever arm %1 (%2) is not a height in m within ±%3 m.")
                      .arg(i == 0 ? tr("on the stand") : tr("on the ship"), text)
                      .arg(session::kMaxLeverArm_m));
      fields[i]->setFocus();
      return false;
    }
    heights[i] = v;
  }
  context_.metadata.standLeverArm_m = heights[0];
  context_.metadata.shipLeverArm_m = heights[1];
  if (test_.session().isOpen()) test_.session().updateMetadata(context_.metadata);
  showProblem({});
  return true;
}

}  // namespace rb::ui
