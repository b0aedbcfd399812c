#include "stand/program_check.h"

#include <cmath>
#include <cstdio>

#include "program/program_eval.h"

namespace rb::hw {
namespace {

std::string text(const char* format, double a, double b) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer, format, a, b);
  return buffer;
}

void checkShape(const program::StandProgram& p, std::vector<std::string>& out) {
  if (!(p.duration_s > 0) || !std::isfinite(p.duration_s))
    out.push_back("duration must be positive");
  if (!(p.ramp_s >= 0) || 2 * p.ramp_s > p.duration_s)
    out.push_back("ramps longer than the program");
  if (p.harmonics.empty() && !p.waveform) out.push_back("the program has no motion");
  if (!p.harmonics.empty() && p.waveform) out.push_back("harmonics and a waveform at once");
  for (const auto& h : p.harmonics)
    if (!std::isfinite(h.frequency_hz) || !std::isfinite(h.amplitude_deg) ||
        !std::isfinite(h.phase_rad) || h.frequency_hz <= 0 || h.amplitude_deg < 0) {
      out.push_back("a harmonic is not finite or not positive");
      break;
    }
  if (p.waveform) {
    if (!(p.waveform->rate_hz > 0) || p.waveform->angle_deg.size() < 2)
      out.push_back("the waveform needs a positive rate and at least two samples");
    for (double v : p.waveform->angle_deg)
      if (!std::isfinite(v)) {
        out.push_back("the waveform has a value that is not finite");
        break;
      }
  }
}

void checkBand(const program::StandProgram& p, const program::StandLimits& l,
               std::vector<std::string>& out) {
  for (const auto& h : p.harmonics)
    if (h.amplitude_deg > 0 &&
        (h.frequency_hz < l.minFrequency_hz || h.frequency_hz > l.maxFrequency_hz)) {
      out.push_back(text("a harmonic at %.6g Hz is outside the stand's band (max %.6g Hz)",
                         h.frequency_hz, l.maxFrequency_hz));
      break;
    }
}

}  // namespace

std::vector<std::string> programViolations(const program::StandProgram& p,
                                           const program::StandLimits& l) {
  std::vector<std::string> out;
  checkShape(p, out);
  if (!out.empty()) return out;
  checkBand(p, l, out);
  const auto peaks = program::peaksOf(program::sampleMotion(p, program::checkRate(p)));
  if (peaks.angle_deg > l.maxAngle_deg)
    out.push_back(
        text("angle %.4g deg exceeds the limit %.4g deg", peaks.angle_deg, l.maxAngle_deg));
  if (peaks.rate_dps > l.maxRate_dps)
    out.push_back(
        text("rate %.4g deg/s exceeds the limit %.4g deg/s", peaks.rate_dps, l.maxRate_dps));
  if (peaks.acc_dps2 > l.maxAcc_dps2)
    out.push_back(text("acceleration %.4g deg/s^2 exceeds the limit %.4g deg/s^2", peaks.acc_dps2,
                       l.maxAcc_dps2));
  return out;
}

}  // namespace rb::hw
