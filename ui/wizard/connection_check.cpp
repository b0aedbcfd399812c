#include "wizard/connection_check.h"

#include "drivers/driver_factory.h"
#include "wizard/run_controller.h"

namespace rb::ui {

ConnectionCheck::ConnectionCheck(QObject* parent) : QObject(parent) {
  timeout_.setSingleShot(true);
  connect(&timeout_, &QTimer::timeout, this, &ConnectionCheck::conclude);
}

ConnectionCheck::~ConnectionCheck() {
  if (stand_) stand_->close();
  if (sensor_) sensor_->close();
}

void ConnectionCheck::start(const Connections& connections, int timeout_ms) {
  stand_ = makeStandFor(connections);
  sensor_ = makeSensorFor(connections);
  hw::attachSimSensor(*sensor_, *stand_);
  connect(stand_.get(), &hw::Stand::opened, this, [this](bool ok, const QString& message) {
    standOk_ = ok;
    standDone_ = true;
    const auto id = stand_->identity();
    lines_ << (ok ? tr("Stand: %1 %2, serial %3").arg(id.vendor, id.model, id.serial)
                  : tr("Stand: %1").arg(message));
    if (ok && stand_->limits()) {
      // By value: limits() returns an optional by value, a reference to its content dangled.
      const program::StandLimits l = *stand_->limits();
      lines_ << tr("Stand limits: ±%1°, %2°/s, %3°/s²")
                    .arg(QLocale().toString(l.maxAngle_deg), QLocale().toString(l.maxRate_dps),
                         QLocale().toString(l.maxAcc_dps2));
    }
  });
  connect(sensor_.get(), &hw::AngleSensor::opened, this, [this](bool ok, const QString& message) {
    sensorDone_ = true;
    if (!ok) lines_ << tr("Sensor: %1").arg(message);
  });
  connect(sensor_.get(), &hw::AngleSensor::samplesReady, this,
          [this](const hw::SensorBlockPtr& block) {
            samples_ += block->samples.size();
            if (samples_ >= 10 && !sensorOk_) {
              sensorOk_ = true;
              lines_ << tr("Sensor: %1, roll %2°")
                            .arg(sensor_->description(),
                                 QLocale().toString(block->samples.back().roll_deg, 'f', 3));
            }
            if (standDone_ && sensorOk_) conclude();
          });
  lines_.clear();
  standOk_ = sensorOk_ = standDone_ = sensorDone_ = false;
  samples_ = 0;
  timeout_.start(timeout_ms);
  stand_->open();
  sensor_->open();
}

void ConnectionCheck::conclude() {
  if (!stand_) return;
  timeout_.stop();
  if (!standDone_) lines_ << tr("Stand: no answer");
  if (!sensorOk_ && sensorDone_) lines_ << tr("Sensor: opened, but no samples arrived");
  if (!sensorDone_) lines_ << tr("Sensor: no answer");
  stand_->close();
  sensor_->close();
  const bool ok = standOk_ && sensorOk_;
  // The drivers are released after the signal handlers have returned.
  stand_.release()->deleteLater();
  sensor_.release()->deleteLater();
  emit finished(ok, lines_.join('\n'));
}

}  // namespace rb::ui
