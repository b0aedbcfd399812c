#pragma once
// Coalesces redraw requests: however often data arrives, a plot is redrawn at most
// maxRate_hz times a second (PulseView's MaxViewAutoUpdateRate = 25 with a single-shot timer).
#include <QObject>
#include <QTimer>
#include <functional>

namespace rb::ui {

class ReplotThrottle : public QObject {
  Q_OBJECT
 public:
  // redraw : what to run, on the GUI thread; maxRate_hz : 1..100
  ReplotThrottle(std::function<void()> redraw, double maxRate_hz, QObject* parent = nullptr);

  // Asks for one redraw; requests made before it runs are folded into it.
  void request();
  int redrawCount() const { return redraws_; }

 private:
  void fire();

  std::function<void()> redraw_;
  QTimer timer_;
  bool pending_ = false;
  int redraws_ = 0;
};

}  // namespace rb::ui
