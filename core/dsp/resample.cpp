#include "dsp/resample.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dsp/error.h"

namespace rb::dsp {
namespace {

// A day at 1 kHz and then some: a longer grid is a corrupt time column, not a record, and would
// only end in an allocation failure (or, beyond 2^64, an undefined conversion).
constexpr double kMaxGridSamples = 1e8;

void checkRecord(const TimedSeries& r, const char* name) {
  if (r.time_s.size() != r.value.size())
    throw Error(std::string("alignRecords(): ") + name + " record has unequal time and value counts");
  if (r.size() < 2) throw Error(std::string("alignRecords(): ") + name + " record has fewer than 2 samples");
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!std::isfinite(r.time_s[i]) || !std::isfinite(r.value[i])) {
      std::ostringstream msg;
      msg << "alignRecords(): " << name << " record has a non-finite value at sample " << i;
      throw Error(msg.str());
    }
    if (i > 0 && !(r.time_s[i] > r.time_s[i - 1])) {
      std::ostringstream msg;
      msg << "alignRecords(): " << name << " time is not increasing at sample " << i << " (t="
          << r.time_s[i] << " s after " << r.time_s[i - 1] << " s)";
      throw Error(msg.str());
    }
  }
}

double medianStep(const TimedSeries& r) {
  std::vector<double> steps(r.size() - 1);
  for (std::size_t i = 1; i < r.size(); ++i) steps[i - 1] = r.time_s[i] - r.time_s[i - 1];
  auto mid = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
  std::nth_element(steps.begin(), mid, steps.end());
  return *mid;
}

void findGaps(const TimedSeries& r, const char* name, double factor, std::vector<Gap>& gaps) {
  const double limit = factor * medianStep(r);
  for (std::size_t i = 1; i < r.size(); ++i) {
    const double step = r.time_s[i] - r.time_s[i - 1];
    if (step > limit) gaps.push_back({name, i, r.time_s[i - 1], step});
  }
}

}  // namespace

double medianRate(const TimedSeries& record) { return 1.0 / medianStep(record); }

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

AlignedPair alignRecords(const TimedSeries& reference, const TimedSeries& device,
                         const AlignOptions& options) {
  checkRecord(reference, "reference");
  checkRecord(device, "device");
  AlignedPair out;
  out.referenceRateHz = medianRate(reference);
  out.deviceRateHz = medianRate(device);
  const double rate = options.rateHz.value_or(std::min(out.referenceRateHz, out.deviceRateHz));
  if (!(rate > 0) || !std::isfinite(rate)) throw Error("alignRecords(): grid rate must be positive");

  const double start = std::max(reference.time_s.front(), device.time_s.front());
  const double end = std::min(reference.time_s.back(), device.time_s.back());
  if (!(end > start)) {
    std::ostringstream msg;
    msg.precision(15);
    msg << "alignRecords(): the records do not overlap in time (reference " << reference.time_s.front()
        << "..." << reference.time_s.back() << " s, device " << device.time_s.front() << "..."
        << device.time_s.back() << " s)";
    throw Error(msg.str());
  }
  const double steps = std::floor((end - start) * rate + 1e-9);
  if (!(steps < kMaxGridSamples)) {
    std::ostringstream msg;
    msg << "alignRecords(): an overlap of " << end - start << " s at " << rate << " Hz needs more than "
        << kMaxGridSamples << " grid samples";
    throw Error(msg.str());
  }
  const auto count = static_cast<std::size_t>(steps) + 1;
  if (count < 2) throw Error("alignRecords(): the overlap holds fewer than 2 grid samples");

  findGaps(reference, "reference", options.gapFactor, out.gaps);
  findGaps(device, "device", options.gapFactor, out.gaps);
  out.reference = {start, rate, interpolateLinear(reference, start, rate, count)};
  out.device = {start, rate, interpolateLinear(device, start, rate, count)};
  return out;
}

}  // namespace rb::dsp
