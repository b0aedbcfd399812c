#pragma once
// Self-describing settings: every driver lists its settings (key, label, type, default, choices,
// unit) so that a settings page can be generated from the list, and takes a QVariantMap back.
#include <QList>
#include <QString>
#include <QStringList>
#include <QVariant>
#include <QVariantMap>

namespace rb::hw {

enum class SettingType { Text, Integer, Real, Bool, Choice, SerialPort };

struct SettingDescriptor {
  QString key;    // "baud", "format", ...
  QString label;  // for a form: "Baud rate"
  SettingType type = SettingType::Text;
  QVariant defaultValue;
  QStringList choices;  // Choice: the allowed values; SerialPort: filled by availablePorts()
  QString unit;         // "deg", "Hz", ...
  double minimum = 0, maximum = 0;  // Integer/Real, when maximum > minimum
  QString help;
};
using SettingsSchema = QList<SettingDescriptor>;

// The defaults of a schema, then `overrides` on top; unknown keys are refused with rb::Error
// naming the key, values of Choice settings must be one of the choices.
QVariantMap resolveSettings(const SettingsSchema& schema, const QVariantMap& overrides);

// Serial ports of this machine ("/dev/ttyUSB0", ...), for SerialPort settings and `devices`.
QStringList availablePorts();

}  // namespace rb::hw
