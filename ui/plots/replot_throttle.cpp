#include "plots/replot_throttle.h"

#include <algorithm>
#include <cmath>

namespace rb::ui {

ReplotThrottle::ReplotThrottle(std::function<void()> redraw, double maxRate_hz, QObject* parent)
    : QObject(parent), redraw_(std::move(redraw)) {
  const double rate = std::clamp(maxRate_hz, 1.0, 100.0);
  timer_.setSingleShot(true);
  timer_.setInterval(static_cast<int>(std::ceil(1000.0 / rate)));
  connect(&timer_, &QTimer::timeout, this, &ReplotThrottle::fire);
}

void ReplotThrottle::request() {
  pending_ = true;
  // The timer only starts from idle, so a burst of requests ends in one redraw per interval.
  if (!timer_.isActive()) timer_.start();
}

void ReplotThrottle::fire() {
  if (!pending_) return;
  pending_ = false;
  ++redraws_;
  redraw_();
}

}  // namespace rb::ui
