#pragma once
// A form generated from a driver's self-describing settings (hw::SettingsSchema): one editor per
// setting — line edit, spin box, check box, combo box or a serial-port chooser — with its unit
// and help as tooltip. values() gives the map the driver takes back.
#include <QMap>
#include <QVariantMap>
#include <QWidget>

#include "drivers/settings.h"

namespace rb::ui {

class SettingsForm : public QWidget {
  Q_OBJECT
 public:
  SettingsForm(const hw::SettingsSchema& schema, const QVariantMap& values,
               QWidget* parent = nullptr);
  QVariantMap values() const;
  QWidget* editor(const QString& key) const { return editors_.value(key); }

 private:
  QWidget* makeEditor(const hw::SettingDescriptor& setting, const QVariant& value);
  hw::SettingsSchema schema_;
  QMap<QString, QWidget*> editors_;
};

}  // namespace rb::ui
