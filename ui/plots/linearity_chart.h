#pragma once
// Stage 1 at a glance (Qt Charts): the gain K against the period, one line per amplitude, the
// tolerance band around K = 1 and each point marked pass (filled) or fail (red cross).
// Fed with the linearity JSON contract: {"tolerance", "points": [{"period_s", "amplitude_deg",
// "gain", "phase_deg", "residual_deg", "thd", "pass"}], "gain_mean", "gain_std", "pass"}.
#include <QChartView>
#include <QJsonObject>
#include <QValueAxis>

namespace rb::ui {

class LinearityChart : public QChartView {
  Q_OBJECT
 public:
  explicit LinearityChart(QWidget* parent = nullptr);
  void setTable(const QJsonObject& linearity);
  int seriesCount() const;
  int axisCount() const;

 private:
  // Draws the table (again on a language change, from the table held).
  void draw(const QJsonObject& linearity);
  // Made once and kept: axes removed and made anew on every point were drawn twice until the
  // removed ones' items were deleted later.
  QValueAxis *xAxis_, *yAxis_;
};

}  // namespace rb::ui
