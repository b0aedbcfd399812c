#pragma once
// Step 2: the operating conditions — a field record, a measurement made now with the connected
// sensor, or a sea model through the ship's roll response — shown as amplitude spectrum and PSD
// with their key figures (significant amplitude, peak and mean period, the 95 % band) — and the
// sensor's height above the roll axis on the stand and on the ship (the lever arms). Both are
// entered here, not on the setup page: they matter as a pair (they move the stand's H to the
// ship's mounting for the prediction on the results page), the ship's belongs to the condition,
// and the stand's is how the sensor is mounted for this test. Stored in the session's metadata.
#include <QButtonGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPushButton>

#include "plots/spectrum_plot.h"
#include "wizard/wizard_page.h"

namespace rb::hw {
class TestLifecycle;
}

namespace rb::ui {

class ConditionsPage : public WizardPage {
  Q_OBJECT
 public:
  enum Source { FieldRecord = 0, MeasureNow = 1, SeaModel = 2 };
  ConditionsPage(TestContext& context, hw::TestLifecycle& test, QWidget* parent = nullptr);

  bool isComplete() const override;
  bool validatePage() override;
  void setFieldRecord(const QString& path, const QString& column = QStringLiteral("roll_deg"));
  void setSource(Source source);
  // Computes the spectrum of the chosen source (in the background); completeChanged() follows.
  void compute();
  bool busy() const { return busy_; }
  // The lever arms as typed (m; empty = not given), for tests and the tour.
  void setLeverArms(const QString& stand_m, const QString& ship_m);

 private:
  // The spectrum of a record, or an error that names the file (or the record) and says why.
  static program::RecordSpectrum recordSpectrum(const dsp::TimedSeries& record,
                                                const QString& file);
  QWidget* buildSources();
  QWidget* buildModel();
  void computeRecord();
  void computeModel();
  void measureNow();
  void show(OperatingConditions conditions);
  QWidget* buildLeverArms();
  // Reads both fields into the metadata; false (with the problem shown) when one is not a height.
  bool collectLeverArms();

  QButtonGroup* source_;
  QLineEdit *path_, *column_;
  QComboBox* seaModel_;
  QDoubleSpinBox *hs_, *tp_, *gamma_, *rollPeriod_, *damping_, *measureDuration_;
  QPushButton* compute_;
  SpectrumPlot *amplitude_, *psd_;
  QLabel* figures_;
  QLineEdit *standLever_, *shipLever_;
  hw::TestLifecycle& test_;
  bool busy_ = false;
};

}  // namespace rb::ui
