#pragma once
// The imo-msc363 profile's page (the test type of IMO MSC.363(92) inclinometers, in place of the
// paper's stand program and linearity steps): its parameters with their defaults, editable,
// checked by program::checkImoParams; Next builds the three stand runs (static heel, regular
// roll, and the irregular roll synthesised from the operating conditions' spectrum scaled to the
// profile's RMS roll) inside the stand limits edited here, on a pool thread and stores the
// parameters with the session (metadata profile / profile.json, as `rollbench-cli demo --profile
// imo-msc363` does).
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSpinBox>

#include "wizard/wizard_page.h"

namespace rb::hw {
class TestLifecycle;
}

namespace rb::ui {

class StandLimitsBox;

class ImoProfilePage : public WizardPage {
  Q_OBJECT
 public:
  ImoProfilePage(TestContext& context, hw::TestLifecycle& test, QWidget* parent = nullptr);

  void initializePage() override;
  bool isComplete() const override { return !busy_; }
  bool validatePage() override;
  bool busy() const { return busy_; }

 private:
  QWidget* buildStatic();
  QWidget* buildRegular();
  QWidget* buildIrregular();
  QWidget* buildEvaluation();
  void show(const program::ImoProfileParams& p);
  // The parameters as typed; false (with the problem shown if `report`) when a list is not
  // numbers.
  bool read(program::ImoProfileParams& p, bool report = true);
  // The parts' stand time as typed, or why they make no profile yet.
  void updatePlan();
  void build(const program::ImoProfileParams& p);

  hw::TestLifecycle& test_;
  QLineEdit *heelSteps_, *rollPeriods_, *rollAmplitudes_;
  QDoubleSpinBox *heelTransition_, *heelSettle_, *heelHold_, *rollRest_, *irregularDuration_,
      *irregularRms_, *angleShare_, *angleFloor_, *timeShare_, *timeFloor_;
  QSpinBox* rollCycles_;
  QComboBox* rule_;
  QLabel* plan_;
  StandLimitsBox* limits_;
  bool busy_ = false, built_ = false, filling_ = false;
};

}  // namespace rb::ui
