#include "drivers/driver_factory.h"

#include "drivers/serial_sensor.h"
#include "drivers/serial_stand.h"
#include "drivers/sim_sensor.h"
#include "drivers/sim_stand.h"

namespace rb::hw {

std::unique_ptr<Stand> makeStand(const QString& where, const QVariantMap& settings) {
  if (where == "sim") {
    auto stand = std::make_unique<SimStand>();
    stand->setSettings(settings);
    return stand;
  }
  auto stand = std::make_unique<SerialStand>();
  QVariantMap s = settings;
  s["port"] = where;
  stand->setSettings(s);
  return stand;
}

std::unique_ptr<AngleSensor> makeSensor(const QString& where, const QString& format,
                                        const QVariantMap& settings) {
  QVariantMap s = settings;
  s["format"] = format;
  std::unique_ptr<AngleSensor> sensor;
  if (where == "sim") {
    sensor = std::make_unique<SimSensor>();
  } else {
    sensor = std::make_unique<SerialSensor>();
    s["port"] = where;
  }
  sensor->setSettings(s);
  return sensor;
}

void attachSimSensor(AngleSensor& sensor, Stand& stand) {
  auto* sim = dynamic_cast<SimSensor*>(&sensor);
  auto* source = dynamic_cast<const MotionSource*>(&stand);
  if (sim && source) sim->setMotionSource(source);
  // The sensor steps right after each stand tick (directly, on one thread), so its stream is as
  // fresh as the stand's: a recorder that ends the run cannot cut the device stream short.
  if (auto* simStand = dynamic_cast<SimStand*>(&stand); sim && simStand)
    QObject::connect(simStand, &SimStand::motionAdvanced, sim, &SimSensor::catchUp);
}

}  // namespace rb::hw
