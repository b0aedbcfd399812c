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

void WizardPage::layOutRecordingStep(QWidget* controls, QWidget* results, QWidget* summary,
                                     QWidget* plot, QWidget* live) {
  auto* left = new QVBoxLayout;
  left->addWidget(controls);
  left->addWidget(results, 1);
  left->addWidget(summary);
  auto* right = new QVBoxLayout;
  right->addWidget(plot, 3);
  right->addWidget(live, 2);
  layOutColumns(left, 2, right, 3);
}

QHBoxLayout* WizardPage::runRow(QWidget* run, QWidget* stop, QWidget* progress) {
  auto* row = new QHBoxLayout;
  row->addWidget(run);
  row->addWidget(stop);
  row->addWidget(progress, 1);
  return row;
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
    connect(line, &QLineEdit::textChanged, this, &WizardPage::refreshMissing);
  } else if (auto* combo = qobject_cast<QComboBox*>(field)) {
    connect(combo, &QComboBox::currentTextChanged, this, &WizardPage::refreshMissing);
  } else if (auto* text = qobject_cast<QPlainTextEdit*>(field)) {
    connect(text, &QPlainTextEdit::textChanged, this, &WizardPage::refreshMissing);
  }
}

// A "fill in the required fields" line follows the fields: it names fewer as they are filled
// and goes when none is left, instead of staying up after the fields are fixed.
void WizardPage::refreshMissing() {
  if (lastMissing_.isEmpty() || problem_->text() != lastMissing_) return;
  showProblem(missingMessage());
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
  lastMissing_ = names.isEmpty()
                     ? QString()
                     : tr("Please fill in the required fields: %1.").arg(names.join(", "));
  return lastMissing_;
}

void WizardPage::showProblem(const QString& text) {
  problem_->setText(text);
  problem_->setVisible(!text.isEmpty());
}

}  // namespace rb::ui
