#include <algorithm>

#include "sim/motion_source.h"

namespace rb::hw {

void MotionHistory::push(double t, double angle) {
  if (points_.size() < capacity_) {
    points_.emplace_back(t, angle);
    return;
  }
  points_[head_] = {t, angle};
  head_ = (head_ + 1) % capacity_;
}

double MotionHistory::newestTime() const {
  const std::size_t n = points_.size();
  return points_[(head_ + n - 1) % n].first;
}

double MotionHistory::at(double t) const {
  if (points_.empty()) return 0.0;
  const std::size_t n = points_.size();
  auto point = [&](std::size_t i) -> const std::pair<double, double>& {
    return points_[(head_ + i) % n];
  };
  if (t <= point(0).first) return point(0).second;
  if (t >= point(n - 1).first) return point(n - 1).second;
  std::size_t lo = 0, hi = n - 1;  // binary search on the ring, oldest to newest
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (point(mid).first <= t ? lo : hi) = mid;
  }
  const auto& [t0, a0] = point(lo);
  const auto& [t1, a1] = point(hi);
  return t1 > t0 ? a0 + (a1 - a0) * (t - t0) / (t1 - t0) : a1;
}

}  // namespace rb::hw
