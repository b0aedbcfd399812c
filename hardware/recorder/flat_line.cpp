#include "recorder/flat_line.h"

#include <algorithm>

namespace rb::hw {

void FlatLineDetector::reset() {
  haveDevice_ = false;
  reference_.clear();
}

// The flat stretch is the longest run of recent samples within one quantum of each other.
void FlatLineDetector::addDevice(double t_s, double value_deg) {
  const double low = std::min(low_, value_deg), high = std::max(high_, value_deg);
  // 0.51 − 0.50 is 0.0100000000000000009 in binary: one quantum with rounding is still one.
  if (!haveDevice_ || high - low > config_.quantum_deg * (1 + 1e-9)) {
    haveDevice_ = true;
    flatSince_ = t_s;
    low_ = high_ = value_deg;
  } else {
    low_ = low, high_ = high;
  }
  lastDevice_ = t_s;
}

void FlatLineDetector::addReference(double t_s, double angle_deg) {
  reference_.push_back({t_s, angle_deg});
  while (reference_.front().t_s < t_s - config_.window_s) reference_.pop_front();
}

std::optional<FlatLine> FlatLineDetector::check() const {
  if (!haveDevice_ || reference_.empty()) return std::nullopt;
  const double duration = lastDevice_ - flatSince_;
  if (duration < config_.window_s) return std::nullopt;
  // Only the stand's motion during the flat stretch counts: at rest, a still sensor is right.
  const double from = std::max(flatSince_, lastDevice_ - config_.window_s);
  double low = 0, high = 0;
  bool any = false;
  for (const Point& p : reference_) {
    if (p.t_s < from) continue;
    low = any ? std::min(low, p.angle_deg) : p.angle_deg;
    high = any ? std::max(high, p.angle_deg) : p.angle_deg;
    any = true;
  }
  if (!any || high - low < config_.minStandTravel_deg) return std::nullopt;
  return FlatLine{flatSince_, duration, 0.5 * (low_ + high_), high - low};
}

}  // namespace rb::hw
