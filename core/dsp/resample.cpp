#include "dsp/resample.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>

#include "dsp/error.h"
#include "dsp/huge_pages.h"
#include "dsp/interpolation.h"

namespace rb::dsp {
namespace {

// A day at 1 kHz and then some: a longer grid is a corrupt time column, not a record, and would
// only end in an allocation failure (or, beyond 2^64, an undefined conversion).
constexpr double kMaxGridSamples = 1e8;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void checkRecord(const TimedSeries& r, const char* name) {
  if (r.time_s.size() != r.value.size())
    throw Error(std::string("alignRecords(): ") + name +
                " record has unequal time and value counts");
  if (r.size() < 2)
    throw Error(std::string("alignRecords(): ") + name + " record has fewer than 2 samples");
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!std::isfinite(r.time_s[i]) || !std::isfinite(r.value[i])) {
      std::ostringstream msg;
      msg << "alignRecords(): " << name << " record has a non-finite value at sample " << i;
      throw Error(msg.str());
    }
    if (i > 0 && !(r.time_s[i] > r.time_s[i - 1])) {
      std::ostringstream msg;
      msg << "alignRecords(): " << name << " time is not increasing at sample " << i
          << " (t=" << r.time_s[i] << " s after " << r.time_s[i - 1] << " s)";
      throw Error(msg.str());
    }
  }
}

// The k-th smallest of the steps of t (what nth_element would select) when they are positive and
// take at most a few dozen distinct values, as a logger's stamps do (a fixed step and its
// rounding: 19 values in a 1 kHz record of "%.3f" stamps): counted by value in one pass through a
// small hash table, without a copy and selection of every step (19 ms of 900 000). nullopt
// otherwise.
std::optional<double> kthStepOfFewValues(const std::vector<double>& t, std::size_t k) {
  constexpr std::size_t kSlots = 128, kMostValues = 48;
  struct Slot {
    std::uint64_t bits = 0;  // 0: empty (a positive double is never all zero bits)
    std::size_t count = 0;
  };
  std::array<Slot, kSlots> table{};
  std::size_t values = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double d = t[i] - t[i - 1];
    if (!(d > 0)) return std::nullopt;  // not a checked record: nth_element decides
    const auto bits = std::bit_cast<std::uint64_t>(d);
    std::size_t slot = (bits * 0x9E3779B97F4A7C15ull) >> 57;  // Fibonacci hashing, 7 bits
    while (table[slot].bits != bits && table[slot].bits != 0) slot = (slot + 1) % kSlots;
    if (table[slot].bits == 0) {
      if (++values > kMostValues) return std::nullopt;
      table[slot].bits = bits;
    }
    ++table[slot].count;
  }
  std::vector<std::pair<double, std::size_t>> counts;
  for (const Slot& s : table)
    if (s.bits != 0) counts.push_back({std::bit_cast<double>(s.bits), s.count});
  std::sort(counts.begin(), counts.end());
  std::size_t below = 0;
  for (const auto& [value, n] : counts) {
    below += n;
    if (below > k) return value;
  }
  return std::nullopt;
}

double medianStep(const TimedSeries& r) {
  if (const auto few = kthStepOfFewValues(r.time_s, (r.size() - 1) / 2)) return *few;
  std::vector<double> steps(r.size() - 1);
  for (std::size_t i = 1; i < r.size(); ++i) steps[i - 1] = r.time_s[i] - r.time_s[i - 1];
  auto mid = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
  std::nth_element(steps.begin(), mid, steps.end());
  return *mid;
}

// step: the record's median step (medianStep), taken once per record (a copy and a selection of
// all its steps).
void findGaps(const TimedSeries& r, const char* name, double factor, double step,
              std::vector<Gap>& gaps) {
  const double limit = factor * step;
  for (std::size_t i = 1; i < r.size(); ++i) {
    const double step = r.time_s[i] - r.time_s[i - 1];
    if (step > limit) gaps.push_back({name, i, r.time_s[i - 1], step});
  }
}

// Cubic (4-point Lagrange) value of r at t, from the samples i-1 .. i+2 around t_i <= t < t_i+1
// (clamped at the ends). Lagrange weights blow up when nodes crowd (two stamps a microsecond
// apart after a burst of frames): where a step among the four is under 0.3 of the median step,
// the value is linear between t_i and t_i+1 instead (bounded by its two samples).
double cubicAt(const TimedSeries& r, std::size_t i, double t, double step) {
  const std::size_t n = r.size();
  const std::size_t first = std::min(i > 0 ? i - 1 : 0, n >= 4 ? n - 4 : 0);
  const std::size_t count = std::min<std::size_t>(4, n);
  bool crowded = count < 4;
  for (std::size_t a = first + 1; a < first + count; ++a)
    crowded = crowded || r.time_s[a] - r.time_s[a - 1] < 0.3 * step;
  if (crowded) {
    const std::size_t j = std::min(i, n - 2);
    const double frac = std::clamp((t - r.time_s[j]) / (r.time_s[j + 1] - r.time_s[j]), 0.0, 1.0);
    return r.value[j] + frac * (r.value[j + 1] - r.value[j]);
  }
  double sum = 0.0;
  for (std::size_t a = first; a < first + count; ++a) {
    double w = 1.0;
    for (std::size_t b = first; b < first + count; ++b)
      if (b != a) w *= (t - r.time_s[b]) / (r.time_s[a] - r.time_s[b]);
    sum += w * r.value[a];
  }
  return sum;
}

// Every step but the gaps' (those as long as the shortest gap, or longer) is the median step, to
// 1e-6 of it.
bool isUniform(const TimedSeries& r, double step, double shortestGap) {
  for (std::size_t i = 1; i < r.size(); ++i) {
    const double d = r.time_s[i] - r.time_s[i - 1];
    if (d < shortestGap && std::fabs(d - step) > 1e-6 * step) return false;
  }
  return true;
}

// A record with jittered times, or single samples missing, resampled onto its own median step by
// cubic interpolation, segment by segment between its gaps (a gap stays a gap). The band-limited
// kernel is a quadrature on uniform samples: on irregular times its sum errs by a share of the
// signal's slope (+-30 % jitter of a 100 Hz record cost 1.8e-3 of a 0.1 Hz sine's amplitude on a
// 10 Hz grid, one sample missing in 37 cost 3.5e-3), while the cubic step errs by (2 pi f h)^4 /
// 200.
TimedSeries regularized(const TimedSeries& r, double step, const std::vector<Gap>& gaps,
                        const char* name) {
  TimedSeries out;
  out.time_s.reserve(r.size() + r.size() / 8);
  out.value.reserve(r.size() + r.size() / 8);
  std::size_t segment = 0, i = 0;
  auto gap = gaps.begin();
  while (segment < r.size()) {
    while (gap != gaps.end() && (gap->record != name || gap->index <= segment)) ++gap;
    const std::size_t end = gap != gaps.end() ? gap->index : r.size();  // one past the segment
    const double t0 = r.time_s[segment], t1 = r.time_s[end - 1];
    // No step inside a segment exceeds the gap limit, so this is at most a few times its samples
    // (counted, not stepped: at 1e300 s adding a step changes nothing).
    const auto count = static_cast<std::size_t>(std::floor((t1 - t0) / step + 1e-9)) + 1;
    for (std::size_t k = 0; k < count; ++k) {
      const double t = t0 + static_cast<double>(k) * step;
      while (i + 1 < end && r.time_s[i + 1] <= t) ++i;
      out.time_s.push_back(t);
      out.value.push_back(cubicAt(r, i, t, step));
    }
    segment = end;
  }
  return out;
}

// A record with its interpolator and the spans around its gaps where it cannot be evaluated.
class Evaluator {
 public:
  Evaluator(const TimedSeries& r, const char* name, double cutoffHz, const std::vector<Gap>& gaps,
            double rateHz)
      : r_(r), interp_(cutoffHz), rate_(rateHz) {
    double shortestGap = INFINITY;
    for (const auto& g : gaps)
      if (g.record == name) {
        holes_.push_back({g.start_s, g.start_s + g.length_s});
        shortestGap = std::min(shortestGap, g.length_s);
      }
    if (!isUniform(r, 1.0 / rateHz, shortestGap))
      uniform_ = regularized(r, 1.0 / rateHz, gaps, name);
  }
  double halfWidth() const { return interp_.halfWidthS(); }
  double passband() const { return interp_.passbandHz(); }
  // NaN where t is within the half-width of a gap.
  double at(double t, bool sameRate) {
    const double hw = interp_.halfWidthS();
    while (hole_ < holes_.size() && holes_[hole_].second <= t - hw) ++hole_;
    if (hole_ < holes_.size() && holes_[hole_].first < t + hw) return kNaN;
    if (sameRate) {  // the same instant on both clocks: the sample itself, not a filtered one
      const double tol = 1e-6 / rate_;
      while (near_ + 1 < r_.size() && r_.time_s[near_] < t - tol) ++near_;
      if (std::fabs(r_.time_s[near_] - t) <= tol) return r_.value[near_];
    }
    // No sample within the kernel's reach (a hole shorter than the gap limit but longer than
    // the kernel, or a time step the gap search did not flag): an invalid sample, never a fault.
    try {
      return interp_.at(uniform_.size() > 0 ? uniform_ : r_, t, hint_);
    } catch (const Error&) {
      return kNaN;
    }
  }

 private:
  const TimedSeries& r_;
  TimedSeries uniform_;  // r_ on its median step when its times are irregular, else empty
  BandLimitedInterpolator interp_;
  double rate_;
  std::vector<std::pair<double, double>> holes_;
  std::size_t hole_ = 0, hint_ = 0, near_ = 0;
};

// Fills NaNs linearly between their valid neighbours (display only) and marks them invalid.
void fillInvalid(std::vector<double>& v, std::vector<std::uint8_t>& valid) {
  const std::size_t n = v.size();
  std::size_t i = 0;
  while (i < n) {
    if (!std::isnan(v[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && std::isnan(v[j])) valid[j++] = 0;
    const double a = i > 0 ? v[i - 1] : (j < n ? v[j] : 0.0);
    const double b = j < n ? v[j] : a;
    for (std::size_t k = i; k < j; ++k)
      v[k] = a + (b - a) * static_cast<double>(k - i + 1) / static_cast<double>(j - i + 1);
    i = j;
  }
}

void throwNoOverlap(const TimedSeries& ref, const TimedSeries& dev, double margin) {
  std::ostringstream msg;
  msg.precision(15);
  if (std::max(ref.time_s.front(), dev.time_s.front()) <
      std::min(ref.time_s.back(), dev.time_s.back()))
    msg << "alignRecords(): the records overlap by less than the interpolator's "
        << std::round(20.0 * margin) / 10.0 << " s";
  else
    msg << "alignRecords(): the records do not overlap in time";
  msg << " (reference " << ref.time_s.front() << "..." << ref.time_s.back() << " s, device "
      << dev.time_s.front() << "..." << dev.time_s.back() << " s)";
  throw Error(msg.str());
}

void checkGridSize(double samples, double span, double rate) {
  if (samples < kMaxGridSamples) return;
  std::ostringstream msg;
  msg << "alignRecords(): an overlap of " << span << " s at " << rate << " Hz needs more than "
      << kMaxGridSamples << " grid samples";
  throw Error(msg.str());
}

TimedSeries deskewed(const TimedSeries& r, double skew) {
  TimedSeries out = r;
  const double mid = 0.5 * (r.time_s.front() + r.time_s.back());
  for (double& t : out.time_s) t -= skew * (t - mid);
  return out;
}

void finish(AlignedPair& out, double start, double rate, std::vector<double>& x,
            std::vector<double>& y) {
  if (x.size() < 2) throw Error("alignRecords(): the overlap holds fewer than 2 grid samples");
  reserveHuge(out.valid, x.size());
  out.valid.assign(x.size(), 1);
  fillInvalid(x, out.valid);
  fillInvalid(y, out.valid);
  if (std::all_of(out.valid.begin(), out.valid.end(), [](std::uint8_t v) { return v != 0; }))
    out.valid.clear();
  out.reference = {start, rate, std::move(x)};
  out.device = {start, rate, std::move(y)};
}

// Both records interpolated onto t0 + k / rate.
void alignUniform(AlignedPair& out, const TimedSeries& ref, const TimedSeries& dev, double rate) {
  if (!(rate > 0) || !std::isfinite(rate))
    throw Error("alignRecords(): grid rate must be positive");
  Evaluator er(ref, "reference", 0.5 * std::min(rate, out.referenceRateHz), out.gaps,
               out.referenceRateHz);
  Evaluator ed(dev, "device", 0.5 * std::min(rate, out.deviceRateHz), out.gaps, out.deviceRateHz);
  const double start =
      std::max(ref.time_s.front() + er.halfWidth(), dev.time_s.front() + ed.halfWidth());
  const double end =
      std::min(ref.time_s.back() - er.halfWidth(), dev.time_s.back() - ed.halfWidth());
  if (!(end > start)) throwNoOverlap(ref, dev, std::max(er.halfWidth(), ed.halfWidth()));
  const double steps = std::floor((end - start) * rate + 1e-9);
  checkGridSize(steps, end - start, rate);
  const auto count = static_cast<std::size_t>(steps) + 1;
  std::vector<double> x, y;
  reserveHuge(x, count);
  reserveHuge(y, count);
  x.resize(count);
  y.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double t = start + static_cast<double>(k) / rate;
    x[k] = er.at(t, false);
    y[k] = ed.at(t, false);
  }
  out.gridRecord = "uniform";
  out.interpolationPassbandHz = std::min(er.passband(), ed.passband());
  finish(out, start, rate, x, y);
}

}  // namespace

std::size_t AlignedPair::validCount() const {
  if (valid.empty()) return reference.size();
  return static_cast<std::size_t>(std::count(valid.begin(), valid.end(), std::uint8_t{1}));
}

double medianRate(const TimedSeries& record) {
  return 1.0 / medianStep(record);
}

TimedSeries timeWindow(const TimedSeries& r, double from_s, double to_s) {
  const auto first = std::lower_bound(r.time_s.begin(), r.time_s.end(), from_s);
  const auto last = std::upper_bound(first, r.time_s.end(), to_s);
  const auto i = first - r.time_s.begin(), j = last - r.time_s.begin();
  return {{first, last}, {r.value.begin() + i, r.value.begin() + j}};
}

std::vector<double> interpolateLinear(const TimedSeries& r, double t0, double rateHz,
                                      std::size_t count) {
  std::vector<double> out(count);
  std::size_t j = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double t = t0 + static_cast<double>(k) / rateHz;
    while (j + 2 < r.size() && r.time_s[j + 1] < t) ++j;
    const double ta = r.time_s[j], tb = r.time_s[j + 1];
    const double frac = std::clamp((t - ta) / (tb - ta), 0.0, 1.0);
    out[k] = r.value[j] + frac * (r.value[j + 1] - r.value[j]);
  }
  return out;
}

AlignedPair alignRecords(const TimedSeries& reference, const TimedSeries& deviceIn,
                         const AlignOptions& options) {
  checkRecord(reference, "reference");
  checkRecord(deviceIn, "device");
  if (!std::isfinite(options.deviceClockSkew) || std::fabs(options.deviceClockSkew) >= 0.1)
    throw Error("alignRecords(): a clock skew must be finite and below 10 %");
  const TimedSeries device =
      options.deviceClockSkew != 0.0 ? deskewed(deviceIn, options.deviceClockSkew) : TimedSeries{};
  const TimedSeries& dev = options.deviceClockSkew != 0.0 ? device : deviceIn;
  AlignedPair out;
  const double referenceStep = medianStep(reference), deviceStep = medianStep(dev);
  out.referenceRateHz = 1.0 / referenceStep;
  out.deviceRateHz = 1.0 / deviceStep;
  findGaps(reference, "reference", options.gapFactor, referenceStep, out.gaps);
  findGaps(dev, "device", options.gapFactor, deviceStep, out.gaps);
  if (options.rateHz) {
    alignUniform(out, reference, dev, *options.rateHz);
    return out;
  }

  // The slower record is the grid; at equal rates the device, so the reference is interpolated.
  const bool deviceIsGrid = out.deviceRateHz <= out.referenceRateHz * (1.0 + 1e-9);
  const TimedSeries& grid = deviceIsGrid ? dev : reference;
  const TimedSeries& fast = deviceIsGrid ? reference : dev;
  const double gridRate = deviceIsGrid ? out.deviceRateHz : out.referenceRateHz;
  const double fastRate = deviceIsGrid ? out.referenceRateHz : out.deviceRateHz;
  const bool sameRate = std::fabs(fastRate / gridRate - 1.0) < 1e-6;
  Evaluator eval(fast, deviceIsGrid ? "reference" : "device", 0.5 * gridRate, out.gaps, fastRate);
  const double hw = eval.halfWidth();
  const double start = std::max(grid.time_s.front(), fast.time_s.front() + hw);
  const double end = std::min(grid.time_s.back(), fast.time_s.back() - hw);
  if (!(end >= start)) throwNoOverlap(reference, dev, hw);
  checkGridSize((end - start) * gridRate, end - start, gridRate);

  const double step = 1.0 / gridRate, gapLimit = options.gapFactor * step;
  std::vector<double> g, f;  // the grid record's values and the faster one's
  reserveHuge(g, static_cast<std::size_t>((end - start) * gridRate) + 2);
  reserveHuge(f, g.capacity());
  double previous = kNaN, first = kNaN;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double t = grid.time_s[i];
    if (t < start) continue;
    if (t > end) break;
    if (std::isnan(first)) first = t;
    if (!std::isnan(previous) && t - previous > gapLimit) {
      // The hole keeps its length on the grid, as invalid samples.
      const double missing = std::max(1.0, std::round((t - previous) / step) - 1.0);
      checkGridSize(static_cast<double>(g.size()) + missing, end - start, gridRate);
      g.insert(g.end(), static_cast<std::size_t>(missing), kNaN);
      f.insert(f.end(), static_cast<std::size_t>(missing), kNaN);
    }
    previous = t;
    g.push_back(grid.value[i]);
    f.push_back(eval.at(t, sameRate));
  }
  out.gridRecord = deviceIsGrid ? "device" : "reference";
  out.interpolationPassbandHz = eval.passband();
  finish(out, first, gridRate, deviceIsGrid ? f : g, deviceIsGrid ? g : f);
  return out;
}

}  // namespace rb::dsp
