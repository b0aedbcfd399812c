#include "program/program_eval.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "dsp/error.h"

namespace rb::program {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

MotionState multisineAt(const std::vector<Harmonic>& harmonics, double t) {
  MotionState s;
  for (const auto& h : harmonics) {
    const double w = kTwoPi * h.frequency_hz;
    const double arg = w * t + h.phase_rad;
    const double sn = std::sin(arg), cs = std::cos(arg);
    s.angle_deg += h.amplitude_deg * sn;
    s.rate_dps += h.amplitude_deg * w * cs;
    s.acc_dps2 -= h.amplitude_deg * w * w * sn;
  }
  return s;
}

// The waveform and its central differences, linearly interpolated at t.
MotionState waveformAt(const Waveform& wave, double t) {
  const auto& x = wave.angle_deg;
  const std::size_t n = x.size();
  if (n < 2) return {};
  const double r = wave.rate_hz;
  const auto rateAt = [&](std::size_t i) {
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = std::min(n - 1, i + 1);
    return (x[hi] - x[lo]) * r / static_cast<double>(hi - lo);
  };
  const auto accAt = [&](std::size_t i) {
    const std::size_t c = std::clamp<std::size_t>(i, 1, n - 2);
    return (x[c + 1] - 2.0 * x[c] + x[c - 1]) * r * r;
  };
  const double u = std::clamp(t * r, 0.0, static_cast<double>(n - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(u), n - 2);
  const double a = u - static_cast<double>(i);
  const auto lerp = [a](double p, double q) { return p + a * (q - p); };
  return {lerp(x[i], x[i + 1]), lerp(rateAt(i), rateAt(i + 1)),
          n > 2 ? lerp(accAt(i), accAt(i + 1)) : 0.0};
}

MotionState applyRamp(const MotionState& s, const RampWeight& w) {
  return {w.value * s.angle_deg, w.first * s.angle_deg + w.value * s.rate_dps,
          w.second * s.angle_deg + 2.0 * w.first * s.rate_dps + w.value * s.acc_dps2};
}

// The steady multisine s, s', s'' at t_i = i / rate by phasor rotation.
void sampleMultisine(const std::vector<Harmonic>& harmonics, double rate, std::size_t count,
                     SampledMotion& out) {
  constexpr std::size_t kAnchor = 1024;
  out.angle_deg.assign(count, 0.0);
  out.rate_dps.assign(count, 0.0);
  out.acc_dps2.assign(count, 0.0);
  for (const auto& h : harmonics) {
    const double w = kTwoPi * h.frequency_hz;
    const std::complex<double> step = std::polar(1.0, w / rate);
    std::complex<double> z;
    for (std::size_t i = 0; i < count; ++i) {
      if (i % kAnchor == 0) z = std::polar(1.0, w * static_cast<double>(i) / rate + h.phase_rad);
      out.angle_deg[i] += h.amplitude_deg * z.imag();
      out.rate_dps[i] += h.amplitude_deg * w * z.real();
      out.acc_dps2[i] -= h.amplitude_deg * w * w * z.imag();
      z *= step;
    }
  }
}

}  // namespace

RampWeight rampWeight(double t, double duration, double ramp) {
  if (t < 0.0 || t > duration) return {0.0, 0.0, 0.0};
  if (!(ramp > 0.0)) return {};
  const double k = std::numbers::pi / ramp;
  if (t < ramp)
    return {0.5 * (1.0 - std::cos(k * t)), 0.5 * k * std::sin(k * t),
            0.5 * k * k * std::cos(k * t)};
  const double tau = duration - t;
  if (tau < ramp)
    return {0.5 * (1.0 - std::cos(k * tau)), -0.5 * k * std::sin(k * tau),
            0.5 * k * k * std::cos(k * tau)};
  return {};
}

MotionState evaluate(const StandProgram& program, double t) {
  const RampWeight w = rampWeight(t, program.duration_s, program.ramp_s);
  if (w.value == 0.0 && w.first == 0.0 && w.second == 0.0) return {};
  const MotionState s =
      program.waveform ? waveformAt(*program.waveform, t) : multisineAt(program.harmonics, t);
  return applyRamp(s, w);
}

SampledMotion sampleMotion(const StandProgram& program, double rate) {
  if (!(rate > 0.0) || !std::isfinite(rate)) throw Error("sampleMotion(): rate must be positive");
  if (!(program.duration_s > 0.0)) throw Error("sampleMotion(): the program has no duration");
  const auto count = static_cast<std::size_t>(std::floor(program.duration_s * rate + 1e-9)) + 1;
  SampledMotion out;
  out.rate_hz = rate;
  if (program.waveform) {
    out.angle_deg.resize(count);
    out.rate_dps.resize(count);
    out.acc_dps2.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      const MotionState m = evaluate(program, static_cast<double>(i) / rate);
      out.angle_deg[i] = m.angle_deg;
      out.rate_dps[i] = m.rate_dps;
      out.acc_dps2[i] = m.acc_dps2;
    }
    return out;
  }
  sampleMultisine(program.harmonics, rate, count, out);
  for (std::size_t i = 0; i < count; ++i) {
    const RampWeight w =
        rampWeight(static_cast<double>(i) / rate, program.duration_s, program.ramp_s);
    const MotionState m = applyRamp({out.angle_deg[i], out.rate_dps[i], out.acc_dps2[i]}, w);
    out.angle_deg[i] = m.angle_deg;
    out.rate_dps[i] = m.rate_dps;
    out.acc_dps2[i] = m.acc_dps2;
  }
  return out;
}

std::vector<double> sampleAngle(const StandProgram& program, double rate) {
  return sampleMotion(program, rate).angle_deg;
}

MotionPeaks peaksOf(const SampledMotion& motion) {
  MotionPeaks p;
  for (std::size_t i = 0; i < motion.size(); ++i) {
    p.angle_deg = std::max(p.angle_deg, std::abs(motion.angle_deg[i]));
    p.rate_dps = std::max(p.rate_dps, std::abs(motion.rate_dps[i]));
    p.acc_dps2 = std::max(p.acc_dps2, std::abs(motion.acc_dps2[i]));
  }
  return p;
}

double highestFrequency(const StandProgram& program) {
  if (program.waveform) return 0.5 * program.waveform->rate_hz;
  double f = 0.0;
  for (const auto& h : program.harmonics) f = std::max(f, h.frequency_hz);
  return f;
}

double checkRate(const StandProgram& program) {
  if (program.waveform) return program.waveform->rate_hz;
  const double ramp = program.ramp_s > 0.0 ? 0.5 / program.ramp_s : 0.0;
  return std::max(4.0, 32.0 * (highestFrequency(program) + ramp));
}

MotionPeaks programPeaks(const StandProgram& program) {
  MotionPeaks p = peaksOf(sampleMotion(program, checkRate(program)));
  const double d = program.duration_s, r = program.ramp_s;
  const double eps = 1e-9 * std::max(1.0, d);
  for (double t : {0.0, r - eps, r, d - r, d - r + eps, d}) {
    const MotionState m = evaluate(program, std::clamp(t, 0.0, d));
    p.angle_deg = std::max(p.angle_deg, std::abs(m.angle_deg));
    p.rate_dps = std::max(p.rate_dps, std::abs(m.rate_dps));
    p.acc_dps2 = std::max(p.acc_dps2, std::abs(m.acc_dps2));
  }
  return p;
}

}  // namespace rb::program
