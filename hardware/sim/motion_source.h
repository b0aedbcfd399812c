#pragma once
// The true motion a simulated sensor sits on: the angle at a host time. SimStand implements it;
// MotionHistory is the ring it answers from (its owner locks it).
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace rb::hw {

class MotionSource {
 public:
  virtual ~MotionSource() = default;
  virtual double angleAt(double host_s) const = 0;
  // The newest host time up to which angleAt() answers from simulated motion. A sensor must not
  // sample later than this: past it angleAt() only holds the last angle, and after a scheduler
  // stall that hold would become a flat stretch of sensor output. Infinity: every time is known
  // (a source at rest, or a closed stand that stays where it stopped).
  virtual double simulatedUntil_s() const { return std::numeric_limits<double>::infinity(); }
};

// The last `capacity` (time, angle) points, linear interpolation between them; before the
// first point the first angle, after the last the last angle.
class MotionHistory {
 public:
  // 60000 points: 60 s of device time at SimStand's 1 ms step, three times the most it
  // simulates in one tick, so a sensor that keeps up tick by tick never reads past the oldest.
  explicit MotionHistory(std::size_t capacity = 60000) : capacity_(capacity) {}
  void push(double t, double angle);
  double at(double t) const;
  bool empty() const { return points_.empty(); }
  double newestTime() const;  // the time of the newest point; only when not empty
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
