#include "main/lab_settings_dialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "common/retranslate.h"

namespace rb::ui {

LabSettingsDialog::LabSettingsDialog(const LabSettings& lab, const QString& sessionFolder,
                                     QWidget* parent)
    : QDialog(parent), original_(lab) {
  retranslate(this, [this] { setWindowTitle(tr("Lab settings")); });
  name_ = new QLineEdit(lab.name);
  name_->setObjectName("labName");
  address_ = new QPlainTextEdit(lab.address);
  address_->setMaximumHeight(70);
  persons_ = new QPlainTextEdit(lab.authorisingPersons.join('\n'));
  persons_->setObjectName("authorisingPersons");
  persons_->setMaximumHeight(90);
  bindToolTip(persons_, [] { return tr("One person per line"); });
  certificate_ = new QLineEdit(lab.certificatePath);
  retranslate(certificate_, [this] {
    retranslate(certificate_, "setPlaceholderText", [w = certificate_] {
      w->setPlaceholderText(tr("empty: a self-signed test certificate"));
    });
  });
  auto* browse = withText(new QPushButton, [] { return tr("Browse…"); });
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Signing certificate"), QString(),
                                                      tr("PKCS#12 (*.p12 *.pfx)"));
    if (!file.isEmpty()) certificate_->setText(file);
  });
  auto* certificateRow = new QHBoxLayout;
  certificateRow->addWidget(certificate_);
  certificateRow->addWidget(browse);
  folder_ = new QLineEdit(sessionFolder);
  problem_ = new QLabel;
  problem_->setStyleSheet("QLabel { color: #b00020; }");
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* form = new QFormLayout(this);
  form->addRow(boundLabel([] { return tr("Lab name *"); }), name_);
  form->addRow(boundLabel([] { return tr("Address *"); }), address_);
  form->addRow(boundLabel([] { return tr("Authorising persons"); }), persons_);
  form->addRow(boundLabel([] { return tr("Certificate"); }), certificateRow);
  form->addRow(boundLabel([] { return tr("Session folder *"); }), folder_);
  form->addRow(problem_);
  form->addRow(buttons);
}

LabSettings LabSettingsDialog::lab() const {
  LabSettings lab = original_;
  lab.name = name_->text().trimmed();
  lab.address = address_->toPlainText().trimmed();
  lab.authorisingPersons.clear();
  for (const QString& line : persons_->toPlainText().split('\n', Qt::SkipEmptyParts)) {
    if (!line.trimmed().isEmpty()) lab.authorisingPersons << line.trimmed();
  }
  lab.certificatePath = certificate_->text().trimmed();
  return lab;
}

void LabSettingsDialog::accept() {
  QStringList missing;
  if (name_->text().trimmed().isEmpty()) missing << tr("Lab name");
  if (address_->toPlainText().trimmed().isEmpty()) missing << tr("Address");
  if (folder_->text().trimmed().isEmpty()) missing << tr("Session folder");
  if (!missing.isEmpty()) {
    problem_->setText(tr("Please fill in the required fields: %1.").arg(missing.join(", ")));
    return;
  }
  QDialog::accept();
}

}  // namespace rb::ui
