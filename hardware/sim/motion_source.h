#pragma once
// The true motion a simulated sensor sits on: the angle at a host time. SimStand implements it;
// MotionHistory is the thread-safe-by-owner ring it answers from.
#include <cstddef>
#include <utility>
#include <vector>

namespace rb::hw {

class MotionSource {
 public:
  virtual ~MotionSource() = default;
  virtual double angleAt(double host_s) const = 0;
};

// The last `capacity` (time, angle) points, linear interpolation between them; before the
// first point the first angle, after the last the last angle.
class MotionHistory {
 public:
  explicit MotionHistory(std::size_t capacity = 20000) : capacity_(capacity) {}
  void push(double t, double angle);
  double at(double t) const;
  void clear() {
    points_.clear();
    head_ = 0;
  }

 private:
  std::size_t capacity_;
  std::vector<std::pair<double, double>> points_;  // ring once full
  std::size_t head_ = 0;                           // oldest point when full
};

}  // namespace rb::hw
