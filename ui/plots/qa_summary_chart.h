#pragma once
// QA at a glance (Qt Charts): the error RMS σ of each listed session as a bar, grouped by the
// device's serial number, with the specified tolerance as a line.
#include <QChartView>
#include <optional>

namespace rb::ui {

struct SigmaEntry {
  QString label;  // e.g. the serial number and date
  double sigma_deg = 0.0;
};

class QaSummaryChart : public QChartView {
  Q_OBJECT
 public:
  explicit QaSummaryChart(QWidget* parent = nullptr);
  void setEntries(const QList<SigmaEntry>& entries, std::optional<double> tolerance_deg);
  int barCount() const { return bars_; }

 private:
  // Draws the bars (again on a language change, from the entries held).
  void draw(const QList<SigmaEntry>& entries, std::optional<double> tolerance_deg);
  int bars_ = 0;
};

}  // namespace rb::ui
