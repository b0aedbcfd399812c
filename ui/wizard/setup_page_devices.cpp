// The setup page's device actions: test the connection, edit a driver's settings.
#include <QDialog>
#include <QDialogButtonBox>
#include <QLabel>
#include <QVBoxLayout>

#include "common/retranslate.h"
#include "common/settings_form.h"
#include "wizard/connection_check.h"
#include "wizard/run_controller.h"
#include "wizard/setup_page.h"

namespace rb::ui {

void SetupPage::testConnection() {
  collect();
  bindText(connectionStatus_, [] { return tr("Connecting…"); });
  auto* check = new ConnectionCheck(this);
  connect(check, &ConnectionCheck::finished, this, [this, check](bool ok, const QString& report) {
    bindText(connectionStatus_, [ok, report] {
      return (ok ? tr("Connected.") : tr("Not connected.")) + "\n" + report;
    });
    check->deleteLater();
  });
  const bool started = attempt(tr("Test connection"), [&] { check->start(context_.connections); });
  if (!started) {
    bindText(connectionStatus_, [] { return tr("Not connected."); });
    check->deleteLater();
  }
}

void SetupPage::editSettings(bool stand) {
  collect();
  std::unique_ptr<QObject> driver;
  hw::SettingsSchema schema;
  const bool made = attempt(tr("Device settings"), [&] {
    if (stand) {
      auto s = makeStandFor(context_.connections);
      schema = s->settingsSchema();
      driver = std::move(s);
    } else {
      auto s = makeSensorFor(context_.connections);
      schema = s->settingsSchema();
      driver = std::move(s);
    }
  });
  if (!made) return;
  QDialog dialog(this);
  dialog.setWindowTitle(stand ? tr("Stand settings") : tr("Sensor settings"));
  auto* form = new SettingsForm(schema, stand ? standSettings_ : sensorSettings_, &dialog);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  auto* problem = new QLabel;
  problem->setObjectName("settingsProblem");
  problem->setWordWrap(true);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, [&dialog, form, problem] {
    problem->setText(form->validate());
    if (problem->text().isEmpty()) dialog.accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  auto* layout = new QVBoxLayout(&dialog);
  layout->addWidget(form);
  layout->addWidget(problem);
  layout->addWidget(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  (stand ? standSettings_ : sensorSettings_) = form->values();
}

}  // namespace rb::ui
