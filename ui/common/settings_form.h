#pragma once
// A form generated from a driver's self-describing settings (hw::SettingsSchema): one editor per
// setting — line edit, spin box, check box, combo box or a serial-port chooser — with its unit
// and help as tooltip; developer settings (fault injection) in a collapsed section of their own.
// values() gives the map the driver takes back: exactly what the form shows, where a setting
// without a default that is left empty (the driver's preset decides) is left out.
#include <QMap>
#include <QVariantMap>
#include <QWidget>

#include "drivers/settings.h"

class QFormLayout;

namespace rb::ui {

class SettingsForm : public QWidget {
  Q_OBJECT
 public:
  SettingsForm(const hw::SettingsSchema& schema, const QVariantMap& values,
               QWidget* parent = nullptr);
  QVariantMap values() const;
  // What makes the shown values unusable (a gain of 0, a bandwidth of 0 Hz, a word in a number
  // field), naming the field, with the field focused; empty when they can be saved.
  QString validate();
  QWidget* editor(const QString& key) const { return editors_.value(key); }

 private:
  QWidget* makeEditor(const hw::SettingDescriptor& setting, const QVariant& value);
  QFormLayout* developerSection();
  QString problemWith(const hw::SettingDescriptor& setting) const;
  hw::SettingsSchema schema_;
  QMap<QString, QWidget*> editors_;
  QFormLayout* developer_ = nullptr;
};

}  // namespace rb::ui
