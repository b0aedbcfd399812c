#pragma once
// The stand's limits as the lab edits them (angle, rate, acceleration, band), starting at the
// defaults the simulated stand keeps: the program page's and the imo-msc363 profile page's box.
// Every program the pages make is synthesised inside these; the stand driver checks each again
// against the stand's own limits before it is sent (hardware/stand/program_check.h).
#include <QCoreApplication>
#include <QGroupBox>

#include "program/stand_program.h"

class QDoubleSpinBox;

namespace rb::ui {

class StandLimitsBox : public QGroupBox {
  Q_DECLARE_TR_FUNCTIONS(rb::ui::StandLimitsBox)

 public:
  explicit StandLimitsBox(QWidget* parent = nullptr);
  program::StandLimits limits() const;

 private:
  QDoubleSpinBox *maxAngle_, *maxRate_, *maxAcc_, *minF_, *maxF_;
};

}  // namespace rb::ui
