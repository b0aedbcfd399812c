#include "program/roll_cycles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "dsp/error.h"

namespace rb::program {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void checkRecord(const dsp::TimedSeries& s) {
  if (s.size() < 8)
    throw Error("rollCycles(): " + std::to_string(s.size()) + " samples are too few");
  for (std::size_t i = 1; i < s.size(); ++i)
    if (!(s.time_s[i] > s.time_s[i - 1]))
      throw Error("rollCycles(): time does not increase at sample " + std::to_string(i + 1));
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Hysteresis from the record itself: the median absolute deviation from the mean is a robust
// measure of the half-range of the roll (for a sine it is A sin(pi/4) = 0.71 A).
double hysteresisOf(const std::vector<double>& x, double mean, const RollCycleOptions& o) {
  std::vector<double> dev;
  dev.reserve(x.size());
  for (double v : x) dev.push_back(std::fabs(v - mean));
  const double halfRange = median(std::move(dev)) / std::sin(std::numbers::pi / 4);
  return std::max(o.hysteresis_deg, o.hysteresisShare * halfRange);
}

// The extreme of samples [first, last] on one side, refined by a parabola through its neighbours.
RollPeak extremeOf(const dsp::TimedSeries& s, std::size_t first, std::size_t last, bool starboard) {
  std::size_t best = first;
  for (std::size_t i = first; i <= last; ++i)
    if (starboard ? s.value[i] > s.value[best] : s.value[i] < s.value[best]) best = i;
  RollPeak p{s.time_s[best], s.value[best], starboard};
  if (best == 0 || best + 1 >= s.size()) return p;
  const double y0 = s.value[best - 1], y1 = s.value[best], y2 = s.value[best + 1];
  const double t0 = s.time_s[best - 1], t1 = s.time_s[best], t2 = s.time_s[best + 1];
  // Parabola through three points with possibly uneven spacing.
  const double d1 = (y1 - y0) / (t1 - t0), d2 = (y2 - y1) / (t2 - t1);
  const double a = (d2 - d1) / (t2 - t0);
  if (a == 0) return p;
  const double b = d1 - a * (t0 + t1);
  const double tv = -b / (2 * a);
  if (tv < t0 || tv > t2) return p;
  p.time_s = tv;
  p.heel_deg = y1 + d1 * (tv - t1) + a * (tv - t0) * (tv - t1);
  return p;
}

}  // namespace

RollCycles rollCycles(const dsp::TimedSeries& heel, const RollCycleOptions& options) {
  checkRecord(heel);
  RollCycles c;
  double sum = 0;
  for (double v : heel.value) sum += v;
  c.meanHeel_deg = sum / static_cast<double>(heel.size());
  c.hysteresis_deg = hysteresisOf(heel.value, c.meanHeel_deg, options);
  const double up = c.meanHeel_deg + c.hysteresis_deg, down = c.meanHeel_deg - c.hysteresis_deg;
  int side = 0;  // +1 in a starboard excursion, -1 port, 0 not yet known
  std::size_t start = 0;
  for (std::size_t i = 0; i < heel.size(); ++i) {
    const double v = heel.value[i];
    const int now = v > up ? 1 : v < down ? -1 : side;
    if (now != side) {
      if (side != 0) {
        c.peaks.push_back(extremeOf(heel, start, i - 1, side > 0));
        c.peaks.back().endTime_s = heel.time_s[i];
      }
      side = now;
      start = i;
    }
  }
  // The excursion still open at the end of the record is incomplete: no peak from it.
  for (std::size_t k = 2; k < c.peaks.size(); ++k) {
    const auto& later = c.peaks[k];
    const auto& earlier = c.peaks[k - 2];
    c.periods.push_back({later.time_s, later.time_s - earlier.time_s, later.starboard});
  }
  return c;
}

RollState rollStateAt(const RollCycles& c, double t) {
  RollState s{kNaN, kNaN, kNaN};
  for (const auto& p : c.periods)
    if (p.time_s <= t) s.period_s = p.period_s;
  for (const auto& p : c.peaks) {
    if (p.endTime_s > t) break;
    if (p.starboard)
      s.amplitudeStarboard_deg = p.heel_deg;
    else
      s.amplitudePort_deg = -p.heel_deg;
  }
  return s;
}

}  // namespace rb::program
