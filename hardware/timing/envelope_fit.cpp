#include "timing/envelope_fit.h"

#include <algorithm>
#include <cmath>

namespace rb::hw {

EnvelopeFit::EnvelopeFit(std::size_t window, std::size_t minPoints)
    : window_(std::max<std::size_t>(window, 8)), minPoints_(std::max<std::size_t>(minPoints, 2)) {}

void EnvelopeFit::reset() {
  points_.clear();
  slope_ = offset_ = spread_ = 0;
}

void EnvelopeFit::push(double x, double arrival) {
  if (points_.empty()) {
    x0_ = x;  // coordinates are kept relative to the first point, for precision
    y0_ = arrival;
  }
  points_.emplace_back(x - x0_, arrival - y0_);
  if (points_.size() > window_) points_.pop_front();
  if (fitted()) refit();
}

// Least-squares slope about the window's means (no running sums: no cancellation), then the
// lower envelope: the smallest residual.
void EnvelopeFit::refit() {
  const double n = static_cast<double>(points_.size());
  double mx = 0, my = 0;
  for (const auto& [x, y] : points_) mx += x, my += y;
  mx /= n, my /= n;
  double sxx = 0, sxy = 0;
  for (const auto& [x, y] : points_) sxx += (x - mx) * (x - mx), sxy += (x - mx) * (y - my);
  if (sxx <= 0) return;
  slope_ = sxy / sxx;
  double low = INFINITY, high = -INFINITY;
  for (const auto& [x, y] : points_) {
    const double r = y - slope_ * x;
    low = std::min(low, r);
    high = std::max(high, r);
  }
  offset_ = low;
  spread_ = high - low;
}

double EnvelopeFit::map(double x) const { return y0_ + offset_ + slope_ * (x - x0_); }

double EnvelopeFit::invert(double y) const { return x0_ + (y - y0_ - offset_) / slope_; }

GridDejitter::GridDejitter(double nominalRate_hz, std::size_t window)
    : nominalPeriod_(nominalRate_hz > 0 ? 1.0 / nominalRate_hz : 0.0), fit_(window, 16) {}

double GridDejitter::period_s() const { return fit_.fitted() ? fit_.slope() : nominalPeriod_; }

double GridDejitter::push(double arrival_s) {
  double index = lastIndex_ + 1;
  // A hole in the grid shows only when the host's delays stay below half a period.
  if (fit_.fitted() && fit_.spread() < 0.5 * fit_.slope() && fit_.slope() > 0) {
    const double fromTime = std::round(fit_.invert(arrival_s - fit_.spread()));
    if (fromTime > index) {
      missing_ += static_cast<std::uint64_t>(fromTime - index);
      index = fromTime;
    }
  }
  fit_.push(index, arrival_s);
  lastIndex_ = index;
  // A refit may move the line a little; the times handed out never go backwards.
  lastTime_ = std::max(fit_.fitted() ? fit_.map(index) : arrival_s, lastTime_ + 1e-9);
  return lastTime_;
}

}  // namespace rb::hw
