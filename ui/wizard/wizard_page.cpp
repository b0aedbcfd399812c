#include "wizard/wizard_page.h"

#include <QComboBox>
#include <QLayout>
#include <QLineEdit>
#include <QPlainTextEdit>

#include "common/retranslate.h"

namespace rb::ui {

namespace {

bool isEmpty(const QWidget* field) {
  if (auto* line = qobject_cast<const QLineEdit*>(field)) return line->text().trimmed().isEmpty();
  if (auto* combo = qobject_cast<const QComboBox*>(field)) {
    return combo->currentText().trimmed().isEmpty();
  }
  if (auto* text = qobject_cast<const QPlainTextEdit*>(field)) {
    return text->toPlainText().trimmed().isEmpty();
  }
  return false;
}

QString plainName(const QLabel* label) {
  QString name = label->text();
  name.remove(QStringLiteral(" *")).remove('&').remove(':');
  return name.trimmed();
}

}  // namespace

WizardPage::WizardPage(TestContext& context, QWidget* parent)
    : QWizardPage(parent), context_(context) {
  problem_ = new QLabel(this);
  problem_->setObjectName("problem");
  problem_->setWordWrap(true);
  problem_->setStyleSheet("QLabel { color: #b00020; }");
  problem_->setVisible(false);
}

void WizardPage::addProblemLine() {
  if (layout()) layout()->addWidget(problem_);
}

void WizardPage::require(QLabel* label, QWidget* field) {
  // After the label's own text binding, so the asterisk comes back in every language.
  retranslate(label, "required", [label] {
    if (!label->text().endsWith(QStringLiteral(" *")))
      label->setText(label->text() + QStringLiteral(" *"));
    label->setToolTip(tr("Required"));
  });
  required_.append({label, field});
  if (auto* line = qobject_cast<QLineEdit*>(field)) {
    connect(line, &QLineEdit::textChanged, this, &QWizardPage::completeChanged);
  }
}

QStringList WizardPage::missingFields() const {
  QStringList names;
  for (const Required& r : required_) {
    if (isEmpty(r.field)) names << plainName(r.label);
  }
  return names;
}

QString WizardPage::missingMessage() const {
  const QStringList names = missingFields();
  if (names.isEmpty()) return {};
  return tr("Please fill in the required fields: %1.").arg(names.join(", "));
}

void WizardPage::showProblem(const QString& text) {
  problem_->setText(text);
  problem_->setVisible(!text.isEmpty());
}

}  // namespace rb::ui
