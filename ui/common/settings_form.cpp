#include "common/settings_form.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QSpinBox>
#include <limits>

namespace rb::ui {

namespace {

QComboBox* choiceBox(const QStringList& choices, const QString& current, bool editable) {
  auto* box = new QComboBox;
  box->setEditable(editable);
  box->addItems(choices);
  if (!current.isEmpty() && box->findText(current) < 0) box->addItem(current);
  box->setCurrentText(current);
  return box;
}

QWidget* numberEditor(const hw::SettingDescriptor& s, const QVariant& value) {
  const bool bounded = s.maximum > s.minimum;
  if (s.type == hw::SettingType::Integer) {
    auto* spin = new QSpinBox;
    spin->setRange(bounded ? static_cast<int>(s.minimum) : std::numeric_limits<int>::min(),
                   bounded ? static_cast<int>(s.maximum) : std::numeric_limits<int>::max());
    spin->setValue(value.toInt());
    if (!s.unit.isEmpty()) spin->setSuffix(" " + s.unit);
    return spin;
  }
  auto* spin = new QDoubleSpinBox;
  spin->setDecimals(6);
  spin->setRange(bounded ? s.minimum : -1e12, bounded ? s.maximum : 1e12);
  spin->setValue(value.toDouble());
  if (!s.unit.isEmpty()) spin->setSuffix(" " + s.unit);
  return spin;
}

}  // namespace

SettingsForm::SettingsForm(const hw::SettingsSchema& schema, const QVariantMap& values,
                           QWidget* parent)
    : QWidget(parent), schema_(schema) {
  auto* form = new QFormLayout(this);
  for (const hw::SettingDescriptor& s : schema_) {
    QWidget* editor = makeEditor(s, values.value(s.key, s.defaultValue));
    editor->setObjectName(s.key);
    editor->setToolTip(s.help);
    editors_.insert(s.key, editor);
    form->addRow(s.label + ":", editor);
  }
}

QWidget* SettingsForm::makeEditor(const hw::SettingDescriptor& s, const QVariant& value) {
  switch (s.type) {
    case hw::SettingType::Integer:
    case hw::SettingType::Real:
      return numberEditor(s, value);
    case hw::SettingType::Bool: {
      auto* box = new QCheckBox;
      box->setChecked(value.toBool());
      return box;
    }
    case hw::SettingType::Choice:
      return choiceBox(s.choices, value.toString(), false);
    case hw::SettingType::SerialPort:
      return choiceBox(hw::availablePorts(), value.toString(), true);
    case hw::SettingType::Text:
      break;
  }
  return new QLineEdit(value.toString());
}

QVariantMap SettingsForm::values() const {
  QVariantMap out;
  for (const hw::SettingDescriptor& s : schema_) {
    QWidget* e = editors_.value(s.key);
    if (auto* spin = qobject_cast<QSpinBox*>(e))
      out[s.key] = spin->value();
    else if (auto* real = qobject_cast<QDoubleSpinBox*>(e))
      out[s.key] = real->value();
    else if (auto* check = qobject_cast<QCheckBox*>(e))
      out[s.key] = check->isChecked();
    else if (auto* combo = qobject_cast<QComboBox*>(e))
      out[s.key] = combo->currentText();
    else if (auto* line = qobject_cast<QLineEdit*>(e))
      out[s.key] = line->text();
  }
  return out;
}

}  // namespace rb::ui
