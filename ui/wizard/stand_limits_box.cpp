#include "wizard/stand_limits_box.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>

#include "common/widgets.h"

namespace rb::ui {

StandLimitsBox::StandLimitsBox(QWidget* parent) : QGroupBox(parent) {
  withTitle(this, [] { return tr("Stand limits"); });
  auto* form = new QFormLayout(this);
  const program::StandLimits defaults;
  maxAngle_ = makeSpin(0.1, 90, defaults.maxAngle_deg, 1, " °");
  maxAngle_->setObjectName("maxAngle");
  maxRate_ = makeSpin(0.1, 500, defaults.maxRate_dps, 1, [] { return tr(" °/s"); });
  maxRate_->setObjectName("maxRate");
  maxAcc_ = makeSpin(0.1, 5000, defaults.maxAcc_dps2, 1, [] { return tr(" °/s²"); });
  maxAcc_->setObjectName("maxAcc");
  minF_ = makeSpin(0, 5, defaults.minFrequency_hz, 3, [] { return tr(" Hz"); });
  maxF_ = makeSpin(0.01, 50, defaults.maxFrequency_hz, 3, [] { return tr(" Hz"); });
  form->addRow(boundLabel([] { return tr("Angle"); }), maxAngle_);
  form->addRow(boundLabel([] { return tr("Rate"); }), maxRate_);
  form->addRow(boundLabel([] { return tr("Acceleration"); }), maxAcc_);
  auto* band = new QHBoxLayout;
  band->addWidget(minF_);
  band->addWidget(maxF_);
  form->addRow(boundLabel([] { return tr("Band"); }), band);
}

program::StandLimits StandLimitsBox::limits() const {
  program::StandLimits l;
  l.maxAngle_deg = maxAngle_->value();
  l.maxRate_dps = maxRate_->value();
  l.maxAcc_dps2 = maxAcc_->value();
  l.minFrequency_hz = minF_->value();
  l.maxFrequency_hz = maxF_->value();
  return l;
}

}  // namespace rb::ui
