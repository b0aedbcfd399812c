#pragma once
// The composition helpers of the CLI, the GUI and the demo: a driver from "sim" or a port name.
#include <QString>
#include <QVariantMap>
#include <memory>

#include "drivers/angle_sensor.h"
#include "drivers/stand.h"

namespace rb::hw {

// "sim" -> SimStand, anything else is a serial port name -> SerialStand. Settings on top of
// the driver's defaults ("port" is set from `where`).
std::unique_ptr<Stand> makeStand(const QString& where, const QVariantMap& settings = {});
// "sim" -> SimSensor (format = its output format), else SerialSensor reading `format`.
std::unique_ptr<AngleSensor> makeSensor(const QString& where, const QString& format,
                                        const QVariantMap& settings = {});
// When both are simulated, the sensor sits on the stand's motion.
void attachSimSensor(AngleSensor& sensor, Stand& stand);

}  // namespace rb::hw
