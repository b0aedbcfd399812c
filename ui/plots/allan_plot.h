#pragma once
// The sensor's noise at rest on log-log axes: the overlapping Allan deviation over octave taus
// with its 68 % intervals as error bars, and the IEEE Std 952 terms fitted to it drawn as their
// slopes (-1/2 white angle noise N, 0 bias instability B, +1/2 random walk K) with their values
// annotated. Fed with the stored "noise" analysis (json/noise_json.h), so a session's shows alike.
#include <QJsonObject>

#include "plots/plot_view.h"

namespace rb::ui {

class AllanPlot : public PlotView {
  Q_OBJECT
 public:
  explicit AllanPlot(QWidget* parent = nullptr);
  void setResult(const QJsonObject& result);
  void clearResult();
  int pointCount() const;
  // The slope annotations shown (one per fitted term), e.g. "−½: N = 0.0021 °·s^½".
  QStringList annotations() const;

 private:
  void draw();
  QJsonObject result_;
  QCPErrorBars* bars_ = nullptr;
  QList<QCPItemText*> labels_;
};

}  // namespace rb::ui
