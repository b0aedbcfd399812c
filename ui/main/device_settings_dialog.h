#pragma once
// Device settings, generated from the drivers' self-describing settings: one tab per driver
// (serial stand, simulated stand, serial sensor, simulated sensor) with every port, format and
// limit the driver declares, a "test connection" for the chosen pair, kept in QSettings.
#include <QDialog>
#include <QLabel>
#include <QTabWidget>

#include "common/app_settings.h"
#include "common/settings_form.h"

namespace rb::ui {

class DeviceSettingsDialog : public QDialog {
  Q_OBJECT
 public:
  DeviceSettingsDialog(AppSettings& settings, QWidget* parent = nullptr);
  void accept() override;
  int formCount() const { return static_cast<int>(forms_.size()); }

 private:
  struct DriverForm {
    QString id;  // "stand/serial", "stand/sim", "sensor/serial", "sensor/sim"
    SettingsForm* form;
  };
  void addDriver(const QString& id, const QString& title, const hw::SettingsSchema& schema);
  void testConnection();

  AppSettings& settings_;
  QTabWidget* tabs_;
  QLabel* status_;
  QList<DriverForm> forms_;
};

}  // namespace rb::ui
