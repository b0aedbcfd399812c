#include "program/imo_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "dsp/error.h"
#include "program/program_eval.h"
#include "program/roll_cycles.h"
#include "program/synthesis.h"

namespace rb::program {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;

void require(bool ok, const std::string& what) {
  if (!ok) throw Error("imo-msc363: " + what);
}

// Appends samples of f(t) for t in [0, duration) at `rate` to `out`.
template <typename F>
void sampleSegment(std::vector<double>& out, double rate, double duration, F f) {
  const auto n = static_cast<std::size_t>(std::llround(duration * rate));
  for (std::size_t i = 0; i < n; ++i) out.push_back(f(static_cast<double>(i) / rate));
}

ImoPart finish(std::vector<double> angle, double rate, const StandLimits& limits,
               std::string description) {
  angle.push_back(0.0);  // back at rest
  ImoPart part;
  part.program.waveform = Waveform{rate, std::move(angle)};
  part.program.duration_s = static_cast<double>(part.program.waveform->angle_deg.size() - 1) / rate;
  part.program.limits = limits;
  part.program.description = std::move(description);
  const auto peaks = programPeaks(part.program);
  require(peaks.angle_deg <= limits.maxAngle_deg && peaks.rate_dps <= limits.maxRate_dps &&
              peaks.acc_dps2 <= limits.maxAcc_dps2,
          part.program.description + " exceeds the stand's limits (peak " +
              std::to_string(peaks.angle_deg) + " deg, " + std::to_string(peaks.rate_dps) +
              " deg/s, " + std::to_string(peaks.acc_dps2) + " deg/s^2)");
  return part;
}

double mean(const dsp::TimedSeries& s, double from, double to) {
  double sum = 0;
  int n = 0;
  auto it = std::lower_bound(s.time_s.begin(), s.time_s.end(), from);
  for (auto i = static_cast<std::size_t>(it - s.time_s.begin()); i < s.size() && s.time_s[i] <= to;
       ++i)
    sum += s.value[i], ++n;
  return n > 0 ? sum / n : kNaN;
}

dsp::TimedSeries slice(const dsp::TimedSeries& s, double from, double to) {
  dsp::TimedSeries out;
  const auto b = std::lower_bound(s.time_s.begin(), s.time_s.end(), from) - s.time_s.begin();
  const auto e = std::upper_bound(s.time_s.begin(), s.time_s.end(), to) - s.time_s.begin();
  out.time_s.assign(s.time_s.begin() + b, s.time_s.begin() + e);
  out.value.assign(s.value.begin() + b, s.value.begin() + e);
  return out;
}

// The reference's roll state by the definitions over the window ending at t; the peak rule's
// hysteresis (its floor and its share of the half-range, whichever binds) scaled by `scale`.
RollState referenceState(const dsp::TimedSeries& ref, double t, double window, double scale = 1.0) {
  const auto w = slice(ref, t - window, t);
  if (w.size() < 8) return {kNaN, kNaN, kNaN};
  RollCycleOptions o;
  o.hysteresis_deg *= scale;
  o.hysteresisShare *= scale;
  return rollStateAt(rollCycles(w, o), w.time_s.back());
}

std::array<double, 3> values(const RollState& s) {
  return {s.period_s, s.amplitudePort_deg, s.amplitudeStarboard_deg};
}

// The record averaged over the last `span` seconds at each sample.
dsp::TimedSeries movingAverage(const dsp::TimedSeries& s, double span) {
  dsp::TimedSeries out = s;
  double sum = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    sum += s.value[i];
    while (s.time_s[first] < s.time_s[i] - span) sum -= s.value[first++];
    out.value[i] = sum / static_cast<double>(i - first + 1);
  }
  return out;
}

double limitOf(double measured, double share, double floor) {
  return std::max(share * std::fabs(measured), floor);
}

void addReading(ImoCriterion& c, double t, double measured, double reference, double limit,
                double expanded, dsp::DecisionRule rule, ImoPartKind part) {
  if (!std::isfinite(measured) || !std::isfinite(reference)) return;
  ImoReading r{t, measured, reference, measured - reference, limit, expanded};
  r.part = part;
  r.decision = dsp::decide(std::fabs(r.error), expanded, limit, rule);
  c.readings.push_back(r);
}

void summarise(ImoCriterion& c) {
  double sum = 0, worst = -1;
  bool fail = false, open = c.readings.empty();
  for (std::size_t i = 0; i < c.readings.size(); ++i) {
    const auto& r = c.readings[i];
    const double e = std::fabs(r.error);
    c.maxError = std::max(c.maxError, e);
    sum += e * e;
    const double closeness = (e + r.expanded) / r.limit;
    if (closeness > worst) worst = closeness, c.binding = i;
    fail |= r.decision == dsp::Decision::Fail;
    open |= r.decision == dsp::Decision::NoStatement;
  }
  if (!c.readings.empty()) c.rmsError = std::sqrt(sum / static_cast<double>(c.readings.size()));
  c.decision = fail ? dsp::Decision::Fail : open ? dsp::Decision::NoStatement : dsp::Decision::Pass;
}

// Standard uncertainty of a quantised record: q / sqrt(12).
double quantisation(const std::vector<double>& values) {
  std::vector<double> finite;
  for (double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  return finite.size() < 3 ? 0.0 : dsp::quantisationStep(finite) / std::sqrt(12.0);
}

struct Resolutions {
  double heel = 0, period = 0, amplitude = 0, encoder = 0, encoderStep_s = 0;
};

Resolutions resolutionsOf(const std::vector<ImoRunData>& runs) {
  std::vector<double> heel, period, amp, enc;
  double spacing = 0;
  std::size_t n = 0;
  for (const auto& r : runs) {
    for (const auto& h : r.hrm)
      heel.push_back(h.heel_deg), period.push_back(h.period_s), amp.push_back(h.amplitudePort_deg),
          amp.push_back(h.amplitudeStarboard_deg);
    enc.insert(enc.end(), r.reference.value.begin(),
               r.reference.value.begin() + std::min<std::size_t>(r.reference.size(), 20000));
    if (r.reference.size() > 1) {
      spacing += r.reference.time_s.back() - r.reference.time_s.front();
      n += r.reference.size() - 1;
    }
  }
  return {quantisation(heel), quantisation(period), quantisation(amp), quantisation(enc),
          n > 0 ? spacing / static_cast<double>(n) : 0.0};
}

void staticReadings(const ImoProfileParams& p, const ImoRunData& run, double delay,
                    const ImoUncertaintyInputs& u, const Resolutions& q, ImoCriterion& heel) {
  const double expanded = 2 * std::hypot(u.referenceUncertainty_deg, q.heel, q.encoder);
  for (const auto& h : run.hrm) {
    const double t = h.t_s - delay - run.runStart_s;  // program time of what it measured
    const bool inHold =
        std::any_of(run.readingWindows.begin(), run.readingWindows.end(),
                    [&](const auto& w) { return t - p.heelWindow_s >= w[0] && t <= w[1]; });
    if (!inHold) continue;
    const double ref = mean(run.reference, h.t_s - delay - p.heelWindow_s, h.t_s - delay);
    addReading(heel, h.t_s, h.heel_deg, ref, limitOf(h.heel_deg, p.angleShare, p.angleFloor_deg),
               expanded, p.rule, run.kind);
  }
}

// Period: two peak times, each the vertex of the least-squares parabola through the crest
// (roll_cycles.h): N samples dt apart over +-w, w = sqrt(2 c) / (2 pi / P) for the crest share c,
// whose values carry the encoder's quantisation u_q. Then u(t_peak) = u_q / (kappa sqrt(S)),
// kappa = A (2 pi / P)^2 the curvature at the peak, S = sum u_i^2 = 2 w^3 / (3 dt) times N_eff / N:
// quantisation errors are independent only across distinct levels, about 2 c A / q of them. At
// least the three samples around the largest (S = 2 dt^2). The calibration of the angle moves no
// peak in time.
double periodExpanded(double period, double amplitude, const Resolutions& q) {
  const double omega = 2 * kPi / period, a = std::max(amplitude, 0.1);
  const double kappa = a * omega * omega, dt = q.encoderStep_s;
  if (!(dt > 0) || !(q.encoder > 0)) return 2 * q.period;
  const double share = RollCycleOptions{}.crestShare;
  const double w = std::sqrt(2 * share) / omega, n = 2 * w / dt;
  const double levels = 2 * share * a / (q.encoder * std::sqrt(12.0));
  const double sum = std::max(2 * w * w * w / (3 * dt) * std::min(1.0, levels / n), 2 * dt * dt);
  const double uPeak = q.encoder / (kappa * std::sqrt(sum));
  return 2 * std::hypot(std::sqrt(2.0) * uPeak, q.period);
}

void rollReadings(const ImoProfileParams& p, const ImoRunData& run, double delay,
                  const ImoUncertaintyInputs& u, const Resolutions& q,
                  std::array<ImoCriterion*, 3> c) {
  const double uAmp = 2 * std::hypot(u.referenceUncertainty_deg, q.amplitude, q.encoder);
  const double recorded = run.reference.time_s.front();
  const auto smoothed = movingAverage(run.reference, p.referenceSmoothing_s);
  for (const auto& h : run.hrm) {
    const double t = h.t_s - delay;
    if (t < run.runStart_s || t > run.runEnd_s) continue;
    const double measured[3] = {h.period_s, h.amplitudePort_deg, h.amplitudeStarboard_deg};
    // The instrument's window holds motion from before this run's recording: no reference.
    if (t - p.rollWindow_s < recorded) {
      for (int k = 0; k < 3; ++k) c[k]->ambiguous += std::isfinite(measured[k]) ? 1 : 0;
      continue;
    }
    const auto now = referenceState(run.reference, t, p.rollWindow_s);
    const auto& ref = values(now);
    const std::array<std::array<double, 3>, 5> others{
        values(referenceState(smoothed, t, p.rollWindow_s)),
        values(referenceState(run.reference, t - p.alignGuard_s, p.rollWindow_s)),
        values(referenceState(run.reference, t + p.alignGuard_s, p.rollWindow_s)),
        values(referenceState(run.reference, t, p.rollWindow_s, 1 - p.hysteresisSpread)),
        values(referenceState(run.reference, t, p.rollWindow_s, 1 + p.hysteresisSpread))};
    const bool small =
        !(std::min(now.amplitudePort_deg, now.amplitudeStarboard_deg) >= p.minPeriodAmplitude_deg);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(measured[k]) || !std::isfinite(ref[k])) continue;
      const bool time = k == 0;
      const double limit = time ? limitOf(measured[k], p.timeShare, p.timeFloor_s)
                                : limitOf(measured[k], p.angleShare, p.angleFloor_deg);
      // The smoothed encoder (others[0]) moves maxima in time, not their height: periods only.
      const bool moves = std::any_of(
          others.begin() + (time ? 0 : 1), others.end(),
          [&](const auto& o) { return !(std::fabs(ref[k] - o[k]) <= p.ambiguityShare * limit); });
      if (moves || (time && small)) {
        ++c[k]->ambiguous;
        continue;
      }
      const double expanded =
          time ? periodExpanded(ref[0], std::min(now.amplitudePort_deg, now.amplitudeStarboard_deg),
                                q)
               : uAmp;
      addReading(*c[k], h.t_s, measured[k], ref[k], limit, expanded, p.rule, run.kind);
    }
  }
}

}  // namespace

std::string imoPartName(ImoPartKind kind) {
  switch (kind) {
    case ImoPartKind::StaticHeel:
      return "static heel";
    case ImoPartKind::RegularRoll:
      return "regular roll";
    case ImoPartKind::IrregularRoll:
      break;
  }
  return "irregular roll";
}

void checkImoParams(const ImoProfileParams& p) {
  require(!p.heelSteps_deg.empty(), "heel_steps_deg is empty");
  require(p.heelTransition_s > 0 && p.heelSettle_s >= 0 && p.heelHold_s > 0,
          "heel_transition_s and heel_hold_s must be positive, heel_settle_s not negative");
  require(!p.rollPeriods_s.empty() && !p.rollAmplitudes_deg.empty(),
          "roll_periods_s and roll_amplitudes_deg must not be empty");
  for (double v : p.rollPeriods_s) require(v > 0, "a roll period is not positive");
  for (double v : p.rollAmplitudes_deg) require(v > 0, "a roll amplitude is not positive");
  require(p.rollCycles >= 1, "roll_cycles must be at least 1");
  require(p.rollRest_s >= 0, "roll_rest_s must not be negative");
  require(p.irregularDuration_s > 0, "irregular_duration_s must be positive");
  require(p.irregularRms_deg >= 0, "irregular_rms_deg must not be negative");
  require(p.rollWindow_s > 0 && p.heelWindow_s > 0 && p.alignGuard_s >= 0,
          "roll_window_s and heel_window_s must be positive, align_guard_s not negative");
  require(p.angleShare >= 0 && p.angleFloor_deg > 0 && p.timeShare >= 0 && p.timeFloor_s > 0,
          "the limits' shares must not be negative and their floors must be positive");
  require(p.waveformRate_hz >= 5, "waveform_rate_hz must be at least 5");
  require(p.hysteresisSpread >= 0 && p.hysteresisSpread < 1,
          "hysteresis_spread must be at least 0 and below 1");
  require(p.minPeriodAmplitude_deg >= 0, "min_period_amplitude_deg must not be negative");
  require(p.referenceSmoothing_s >= 0 && p.ambiguityShare >= 0,
          "reference_smoothing_s and ambiguity_share must not be negative");
}

ImoPart imoStaticProgram(const ImoProfileParams& p, const StandLimits& limits) {
  checkImoParams(p);
  std::vector<double> angle;
  std::vector<std::array<double, 2>> windows;
  const double rate = p.waveformRate_hz;
  double from = 0.0;
  for (double to : p.heelSteps_deg) {
    sampleSegment(angle, rate, p.heelTransition_s, [&](double t) {
      return from + (to - from) * 0.5 * (1 - std::cos(kPi * t / p.heelTransition_s));
    });
    const double holdStart = static_cast<double>(angle.size()) / rate + p.heelSettle_s;
    sampleSegment(angle, rate, p.heelSettle_s + p.heelHold_s, [&](double) { return to; });
    windows.push_back({holdStart, holdStart + p.heelHold_s});
    from = to;
  }
  if (from != 0.0)
    sampleSegment(angle, rate, p.heelTransition_s, [&](double t) {
      return from * 0.5 * (1 + std::cos(kPi * t / p.heelTransition_s));
    });
  auto part = finish(std::move(angle), rate, limits, "imo-msc363 static heel");
  part.readingWindows = std::move(windows);
  return part;
}

StandProgram imoIrregularProgram(dsp::Spectrum psd, const ImoProfileParams& p,
                                 const StandLimits& limits, const std::string& source) {
  checkImoParams(p);
  double variance = 0;
  for (double g : psd.density) variance += g * psd.step_hz();
  const bool scaled = p.irregularRms_deg > 0 && variance > 0;
  if (scaled)
    for (double& g : psd.density) g *= p.irregularRms_deg * p.irregularRms_deg / variance;
  SynthesisOptions o;
  o.duration_s = p.irregularDuration_s;
  auto program = synthesizeProgram(psd, limits, o).program;
  program.description = "imo-msc363 irregular roll: multisine from " + source;
  if (scaled)
    program.description +=
        ", scaled to " + std::to_string(p.irregularRms_deg).substr(0, 4) + " deg RMS";
  return program;
}

ImoPart imoRegularProgram(const ImoProfileParams& p, const StandLimits& limits) {
  checkImoParams(p);
  std::vector<double> angle;
  const double rate = p.waveformRate_hz;
  for (double a : p.rollAmplitudes_deg)
    for (double period : p.rollPeriods_s) {
      const double w = 2 * kPi / period, steady = p.rollCycles * period;
      const double length = steady + 2 * period;  // a cycle of ramp in and one out
      sampleSegment(angle, rate, length, [&](double t) {
        double envelope = 1.0;
        if (t < period) envelope = 0.5 * (1 - std::cos(kPi * t / period));
        if (t > length - period) envelope = 0.5 * (1 - std::cos(kPi * (length - t) / period));
        return a * envelope * std::sin(w * t);
      });
      sampleSegment(angle, rate, p.rollRest_s, [](double) { return 0.0; });
    }
  return finish(std::move(angle), rate, limits, "imo-msc363 regular roll");
}

double instrumentDelay_s(const dsp::TimedSeries& ref, const dsp::TimedSeries& dev,
                         double maxDelay_s) {
  if (ref.size() < 16 || dev.size() < 16) return 0.0;
  double best = 0.0, bestScore = -1.0;
  for (double lag = 0.0; lag <= maxDelay_s + 1e-12; lag += 0.005) {
    double xy = 0, xx = 0, yy = 0;
    std::size_t j = 0;
    for (std::size_t i = 0; i < dev.size(); i += 2) {
      const double t = dev.time_s[i] - lag;
      while (j + 1 < ref.size() && ref.time_s[j + 1] < t) ++j;
      if (t < ref.time_s.front() || j + 1 >= ref.size()) continue;
      const double f = (t - ref.time_s[j]) / (ref.time_s[j + 1] - ref.time_s[j]);
      const double x = ref.value[j] + f * (ref.value[j + 1] - ref.value[j]);
      xy += x * dev.value[i], xx += x * x, yy += dev.value[i] * dev.value[i];
    }
    if (xx <= 0 || yy <= 0) continue;
    const double score = xy / std::sqrt(xx * yy);
    if (score > bestScore) bestScore = score, best = lag;
  }
  return best;
}

ImoEvaluation evaluateImoProfile(const ImoProfileParams& p, const std::vector<ImoRunData>& runs,
                                 const ImoUncertaintyInputs& u) {
  checkImoParams(p);
  ImoEvaluation out;
  for (const char* name :
       {"heel_angle", "roll_period", "roll_amplitude_port", "roll_amplitude_starboard"}) {
    ImoCriterion c;
    c.name = name;
    c.unit = std::string(name) == "roll_period" ? "s" : "deg";
    out.criteria.push_back(std::move(c));
  }
  const auto q = resolutionsOf(runs);
  for (const auto& run : runs) {
    require(run.reference.size() >= 16, "a run holds too few encoder samples");
    // The instrument's angle stream lines the HRM reports up with the encoder; a run without it
    // is taken as undelayed.
    double level = 0;
    for (double v : run.reference.value) level += v;
    level /= static_cast<double>(run.reference.size());
    auto centred = [level](dsp::TimedSeries s) {
      for (double& v : s.value) v -= level;
      return s;
    };
    const double delay = instrumentDelay_s(centred(run.reference), centred(run.device));
    out.delays_s.push_back(delay);
    if (run.kind == ImoPartKind::StaticHeel)
      staticReadings(p, run, delay, u, q, out.criteria[0]);
    else
      rollReadings(p, run, delay, u, q, {&out.criteria[1], &out.criteria[2], &out.criteria[3]});
  }
  for (auto& c : out.criteria) summarise(c);
  return out;
}

}  // namespace rb::program
