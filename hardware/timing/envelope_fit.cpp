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

// Least-squares slope about the window's means (no running sums: no cancellation).
double EnvelopeFit::leastSquaresSlope() const {
  const double n = static_cast<double>(points_.size());
  double mx = 0, my = 0;
  for (const auto& [x, y] : points_) mx += x, my += y;
  mx /= n, my /= n;
  double sxx = 0, sxy = 0;
  for (const auto& [x, y] : points_) sxx += (x - mx) * (x - mx), sxy += (x - mx) * (y - my);
  return sxx > 0 ? sxy / sxx : 0.0;
}

// The lowest point (least delayed arrival) of points [from, to) about a line of slope s:
// its x and its residual.
std::pair<double, double> EnvelopeFit::lowestPoint(std::size_t from, std::size_t to,
                                                   double s) const {
  std::pair<double, double> best{0.0, INFINITY};
  for (std::size_t i = from; i < to; ++i) {
    const auto& [x, y] = points_[i];
    if (y - s * x < best.second) best = {x, y - s * x};
  }
  return best;
}

void EnvelopeFit::refit() {
  const double prior = prior_ > 0 ? prior_ : leastSquaresSlope();
  if (!(prior > 0)) return;
  // Correct the prior by the line through the least delayed points of the window's first and
  // last quarters (a long baseline keeps the correction's own jitter small).
  const std::size_t quarter = points_.size() / 4;
  const auto [x1, r1] = lowestPoint(0, quarter, prior);
  const auto [x2, r2] = lowestPoint(points_.size() - quarter, points_.size(), prior);
  const double span = points_.back().first - points_.front().first;
  slope_ = quarter > 0 && x2 - x1 > 0.5 * span ? prior + (r2 - r1) / (x2 - x1) : prior;
  double low = INFINITY, high = -INFINITY;
  for (const auto& [x, y] : points_) {
    const double r = y - slope_ * x;
    low = std::min(low, r);
    high = std::max(high, r);
  }
  offset_ = low;
  spread_ = high - low;
}

double EnvelopeFit::map(double x) const {
  return y0_ + offset_ + slope_ * (x - x0_);
}

double EnvelopeFit::invert(double y) const {
  return x0_ + (y - y0_ - offset_) / slope_;
}

GridDejitter::GridDejitter(double nominalRate_hz, std::size_t window)
    : nominalPeriod_(nominalRate_hz > 0 ? 1.0 / nominalRate_hz : 0.0), fit_(window, 16) {
  fit_.setSlopePrior(nominalPeriod_);
}

double GridDejitter::period_s() const {
  return fit_.fitted() ? fit_.slope() : nominalPeriod_;
}

double GridDejitter::push(double arrival_s) {
  double index = lastIndex_ + 1;
  // A hole in the grid shows only when the host's delays stay well below a period, on a fit
  // over a full window; a new record delay of up to 1.5 periods is not taken for a lost frame.
  if (fit_.full() && fit_.spread() < 0.25 * fit_.slope() && fit_.slope() > 0) {
    const double excess = fit_.invert(arrival_s - fit_.spread()) - index;
    if (excess >= 1.5) {
      const double skipped = std::round(excess);
      missing_ += static_cast<std::uint64_t>(skipped);
      index += skipped;
    }
  }
  fit_.push(index, arrival_s);
  lastIndex_ = index;
  // A refit may move the line a little; the times handed out never go backwards.
  lastTime_ = std::max(fit_.fitted() ? fit_.map(index) : arrival_s, lastTime_ + 1e-9);
  return lastTime_;
}

}  // namespace rb::hw
