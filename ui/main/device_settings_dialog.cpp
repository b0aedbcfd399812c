#include "main/device_settings_dialog.h"

#include <QDialogButtonBox>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include "common/retranslate.h"
#include "common/user_message.h"
#include "drivers/driver_factory.h"
#include "wizard/connection_check.h"

namespace rb::ui {

namespace {

// A port name only to make a serial driver and read its settings; nothing is opened.
QString anyPort() {
  return hw::availablePorts().value(0, QStringLiteral("/dev/ttyUSB0"));
}

}  // namespace

DeviceSettingsDialog::DeviceSettingsDialog(AppSettings& settings, QWidget* parent)
    : QDialog(parent), settings_(settings) {
  retranslate(this, [this] { setWindowTitle(tr("Device settings")); });
  tabs_ = new QTabWidget;
  addDriver("stand/serial", tr("Stand (serial)"), hw::makeStand(anyPort())->settingsSchema());
  addDriver("stand/sim", tr("Stand (simulated)"), hw::makeStand("sim")->settingsSchema());
  addDriver("sensor/serial", tr("Sensor (serial)"),
            hw::makeSensor(anyPort(), "tss1")->settingsSchema());
  addDriver("sensor/sim", tr("Sensor (simulated)"),
            hw::makeSensor("sim", "tss1")->settingsSchema());
  status_ = new QLabel;
  status_->setObjectName("deviceStatus");
  status_->setWordWrap(true);
  auto* test = withText(new QPushButton, [] { return tr("&Test connection"); });
  connect(test, &QPushButton::clicked, this, &DeviceSettingsDialog::testConnection);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->addButton(test, QDialogButtonBox::ActionRole);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(tabs_, 1);
  layout->addWidget(status_);
  layout->addWidget(buttons);
  resize(560, 640);
}

void DeviceSettingsDialog::addDriver(const QString& id, const QString& title,
                                     const hw::SettingsSchema& schema) {
  auto* form = new SettingsForm(schema, settings_.deviceSettings(id));
  form->setObjectName(id);
  auto* scroll = new QScrollArea;
  scroll->setWidget(form);
  scroll->setWidgetResizable(true);
  tabs_->addTab(scroll, title);
  forms_.append({id, form});
}

// Saves exactly what the tabs show, or nothing while one of them holds a value no device can
// take (the message names the field; its tab comes to the front).
void DeviceSettingsDialog::accept() {
  for (int i = 0; i < forms_.size(); ++i) {
    const QString problem = forms_.at(i).form->validate();
    if (problem.isEmpty()) continue;
    tabs_->setCurrentIndex(i);
    forms_.at(i).form->validate();  // the field focused on its now visible tab
    status_->setText(tr("Nothing was saved. %1 (tab \"%2\")").arg(problem, tabs_->tabText(i)));
    return;
  }
  for (const DriverForm& f : forms_) settings_.setDeviceSettings(f.id, f.form->values());
  QDialog::accept();
}

void DeviceSettingsDialog::testConnection() {
  // The pair of the open tab's kind: a serial tab tests the serial drivers, else the simulators.
  const bool serial = forms_.at(tabs_->currentIndex()).id.endsWith("serial");
  Connections c;
  const QVariantMap stand = forms_.at(serial ? 0 : 1).form->values();
  const QVariantMap sensor = forms_.at(serial ? 2 : 3).form->values();
  c.stand = serial ? stand.value("port").toString() : QStringLiteral("sim");
  c.sensor = serial ? sensor.value("port").toString() : QStringLiteral("sim");
  c.sensorFormat = sensor.value("format", "tss1").toString();
  c.standSettings = stand;
  c.sensorSettings = sensor;
  status_->setText(tr("Connecting…"));
  auto* check = new ConnectionCheck(this);
  connect(check, &ConnectionCheck::finished, this, [this, check](bool ok, const QString& report) {
    status_->setText((ok ? tr("Connected.") : tr("Not connected.")) + "\n" + report);
    check->deleteLater();
  });
  try {
    check->start(c);
  } catch (const std::exception& e) {
    status_->setText(tr("Not connected: %1").arg(userMessage(e)));
    check->deleteLater();
  }
}

}  // namespace rb::ui
