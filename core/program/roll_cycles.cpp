#include "program/roll_cycles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include <Eigen/Dense>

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

// The least-squares parabola through samples [lo, hi], centred on t_c: its vertex, or nothing
// when it opens the wrong way or its vertex lies outside the samples.
std::optional<RollPeak> vertexOf(const dsp::TimedSeries& s, std::size_t lo, std::size_t hi,
                                 double tc, bool starboard) {
  // Normal equations of y = c0 + c1 u + c2 u^2, u = t - t_c.
  double m[5] = {0, 0, 0, 0, 0}, r[3] = {0, 0, 0};
  for (std::size_t i = lo; i <= hi; ++i) {
    const double u = s.time_s[i] - tc, y = s.value[i];
    double p = 1;
    for (int k = 0; k < 5; ++k) {
      m[k] += p;
      if (k < 3) r[k] += p * y;
      p *= u;
    }
  }
  const Eigen::Matrix3d a{{m[0], m[1], m[2]}, {m[1], m[2], m[3]}, {m[2], m[3], m[4]}};
  const Eigen::Vector3d c = a.ldlt().solve(Eigen::Vector3d(r[0], r[1], r[2]));
  if (!c.allFinite() || (starboard ? c[2] >= 0 : c[2] <= 0)) return std::nullopt;
  const double uv = -c[1] / (2 * c[2]);
  if (uv < s.time_s[lo] - tc || uv > s.time_s[hi] - tc) return std::nullopt;
  return RollPeak{tc + uv, c[0] + c[1] * uv + c[2] * uv * uv, starboard};
}

// The extreme of samples [first, last] on one side: the vertex of the least-squares parabola
// through the crest around the largest sample, the contiguous samples within crestShare of the
// excursion's height above the mean (noise averages out over many samples; at least the three
// around the largest), else that sample itself.
RollPeak extremeOf(const dsp::TimedSeries& s, std::size_t first, std::size_t last, bool starboard,
                   double mean, double crestShare) {
  std::size_t best = first;
  for (std::size_t i = first; i <= last; ++i)
    if (starboard ? s.value[i] > s.value[best] : s.value[i] < s.value[best]) best = i;
  const RollPeak sample{s.time_s[best], s.value[best], starboard};
  const double sign = starboard ? 1.0 : -1.0;
  const double floor = sign * s.value[best] - crestShare * sign * (s.value[best] - mean);
  std::size_t lo = best, hi = best;
  while (lo > first && sign * s.value[lo - 1] >= floor) --lo;
  while (hi < last && sign * s.value[hi + 1] >= floor) ++hi;
  lo = std::min(lo, best > 0 ? best - 1 : best);
  hi = std::max(hi, std::min(best + 1, s.size() - 1));
  if (hi - lo < 2) return sample;
  return vertexOf(s, lo, hi, s.time_s[best], starboard).value_or(sample);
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
        c.peaks.push_back(
            extremeOf(heel, start, i - 1, side > 0, c.meanHeel_deg, options.crestShare));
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
