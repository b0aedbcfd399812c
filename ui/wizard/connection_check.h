#pragma once
// "Test connection": opens the stand and the sensor of the setup for a moment, reports what
// answered (the stand's identity and limits, the sensor's first samples) and closes them again.
// Asynchronous; the drivers report by signals, a timeout catches a silent device.
#include <QObject>
#include <QTimer>
#include <memory>

#include "drivers/angle_sensor.h"
#include "drivers/stand.h"
#include "wizard/test_context.h"

namespace rb::ui {

class ConnectionCheck : public QObject {
  Q_OBJECT
 public:
  explicit ConnectionCheck(QObject* parent = nullptr);
  ~ConnectionCheck() override;
  // Throws rb::Error when the drivers cannot be made from the settings.
  void start(const Connections& connections, int timeout_ms = 3000);

 signals:
  void finished(bool ok, const QString& report);

 private:
  void conclude();
  std::unique_ptr<hw::Stand> stand_;
  std::unique_ptr<hw::AngleSensor> sensor_;
  QTimer timeout_;
  QStringList lines_;
  bool standOk_ = false, sensorOk_ = false, standDone_ = false, sensorDone_ = false;
  std::uint64_t samples_ = 0;
};

}  // namespace rb::ui
