#pragma once
// A flat-lined or stuck sensor: its output does not change (by more than its quantisation) for
// a while during which the stand moves. Such a record is worthless — a gain of 0, a frozen
// firmware, a cable on the wrong channel — and the recorder stops the run on it. Plain code on
// record time, fed with every sample of both streams; no Qt.
#include <deque>
#include <optional>

namespace rb::hw {

struct FlatLineConfig {
  double window_s = 3.0;            // flat at least this long (record time) ...
  double minStandTravel_deg = 0.5;  // ... while the stand covered at least this range
  double quantum_deg = 0.01;        // changes up to this are not a change (TSS1: 0.01°)
};

struct FlatLine {
  double since_s = 0.0;          // the first sample of the flat stretch
  double duration_s = 0.0;       // how long it has been flat
  double value_deg = 0.0;        // what the sensor keeps reporting
  double standTravel_deg = 0.0;  // the stand's range meanwhile (over the last window)
};

class FlatLineDetector {
 public:
  explicit FlatLineDetector(FlatLineConfig config = {}) : config_(config) {}
  void reset();
  void addDevice(double t_s, double value_deg);
  void addReference(double t_s, double angle_deg);
  // The flat stretch, once it lasts a window with the stand moving; nothing otherwise.
  std::optional<FlatLine> check() const;

 private:
  struct Point {
    double t_s, angle_deg;
  };
  FlatLineConfig config_;
  bool haveDevice_ = false;
  double flatSince_ = 0.0, lastDevice_ = 0.0, low_ = 0.0, high_ = 0.0;
  std::deque<Point> reference_;  // the last window of the stand's angle
};

}  // namespace rb::hw
