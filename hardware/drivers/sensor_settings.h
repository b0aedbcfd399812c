#pragma once
// The settings every sensor driver shares (format, axes, ASCII layout, XDR names) and their
// translation into ParserOptions.
#include "drivers/settings.h"
#include "frames/sensor_frame.h"

namespace rb::hw {

SettingsSchema formatSettings(const QString& defaultFormat);
ParserOptions parserOptionsFrom(const QVariantMap& settings);  // rb::Error on a bad format
SensorFormat formatFrom(const QVariantMap& settings);
QStringList formatChoices();

}  // namespace rb::hw
