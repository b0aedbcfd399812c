#pragma once
// The trend of a model from the archive (Qt Charts): σ and U of every test over time, the mean
// and the control limits (mean ± 3 sd of the lab's accepted results) as lines, and the points
// outside the limits marked.
#include <QChartView>

#include "archive/archive_store.h"

namespace rb::ui {

class ArchiveTrendChart : public QChartView {
  Q_OBJECT
 public:
  explicit ArchiveTrendChart(QWidget* parent = nullptr);
  void setTrend(const archive::Trend& trend);
  int pointCount() const { return points_; }
  int outsideCount() const { return outside_; }

 private:
  int points_ = 0, outside_ = 0;
};

}  // namespace rb::ui
