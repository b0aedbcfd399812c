#pragma once
// Small widget factories the pages share.
#include <QDoubleSpinBox>
#include <functional>

#include "common/retranslate.h"

namespace rb::ui {

// A spin box for a quantity: range lo..hi, `decimals` places, a unit suffix (" s", " °").
inline QDoubleSpinBox* makeSpin(double lo, double hi, double value, int decimals,
                                const QString& suffix) {
  auto* s = new QDoubleSpinBox;
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setValue(value);
  s->setSuffix(suffix);
  return s;
}

// The same with a translated unit suffix (" Hz"), which follows the interface language.
inline QDoubleSpinBox* makeSpin(double lo, double hi, double value, int decimals,
                                std::function<QString()> suffix) {
  auto* s = makeSpin(lo, hi, value, decimals, QString());
  retranslate(s, "suffix", [s, suffix] { s->setSuffix(suffix()); });
  return s;
}

}  // namespace rb::ui
