#pragma once
// Robust mapping of a device's regular time base onto the host clock. The host sees each frame
// after a delay that is never negative (buffering, scheduling, bursts), so the true line is the
// lower envelope of the (x, arrival) points over a sliding window. The slope starts from a prior
// (the nominal period, or least squares when none is known) and is corrected by the line through
// the lowest points of the window's two halves, so that late bursts (a starved host, a busy USB
// adapter) do not tilt it; the offset is the smallest residual. Used for
//   - dejitter of fixed-rate sensors (x = frame index, slope = period), and
//   - the stand's t_us (x = device time, slope = drift, offset = clock offset).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>

namespace rb::hw {

class EnvelopeFit {
 public:
  // window: points kept (>= 8); minPoints: below this, map() returns the arrival itself.
  explicit EnvelopeFit(std::size_t window = 512, std::size_t minPoints = 16);
  // The slope to start from, e.g. a sensor's nominal period; 0: least squares.
  void setSlopePrior(double slope) { prior_ = slope; }
  void push(double x, double arrival);
  // The host time of device coordinate x on the fitted line.
  double map(double x) const;
  double invert(double y) const;  // the x whose line time is y
  // Residual range over the window: the host's delay spread (jitter) above the envelope.
  double spread() const { return spread_; }
  bool fitted() const { return points_.size() >= minPoints_; }
  bool full() const { return points_.size() >= window_; }
  double slope() const { return slope_; }
  double offset() const { return offset_; }
  void reset();

 private:
  void refit();
  double leastSquaresSlope() const;
  std::pair<double, double> lowestPoint(std::size_t from, std::size_t to, double slope) const;
  std::size_t window_, minPoints_;
  std::deque<std::pair<double, double>> points_;
  double x0_ = 0, y0_ = 0;
  double slope_ = 0, offset_ = 0, spread_ = 0;
  double prior_ = 0;
};

// Dejitter of a fixed-rate stream: frame arrivals -> times on a regular grid. The grid index of
// each frame comes from the fitted period, so dropped frames leave a hole instead of shifting
// later frames; missing() counts those holes.
class GridDejitter {
 public:
  explicit GridDejitter(double nominalRate_hz, std::size_t window = 512);
  // arrival: host time of the frame's first byte. Returns the dejittered time.
  double push(double arrival_s);
  std::uint64_t missing() const { return missing_; }
  std::uint64_t lastIndex() const {
    return lastIndex_ < 0 ? 0 : static_cast<std::uint64_t>(lastIndex_);
  }
  double period_s() const;

 private:
  double nominalPeriod_;
  EnvelopeFit fit_;
  double lastIndex_ = -1, lastTime_ = -INFINITY;
  std::uint64_t missing_ = 0;
};

}  // namespace rb::hw
