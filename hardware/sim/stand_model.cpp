#include "sim/stand_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "program/program_eval.h"
#include "stand/program_check.h"

namespace rb::hw {
namespace {

constexpr double kSaturationMargin = 1.25;  // the drive saturates a little above the rated limits

}  // namespace

std::string standModeName(StandMode m) {
  switch (m) {
    case StandMode::Idle:
      return "IDLE";
    case StandMode::Ready:
      return "READY";
    case StandMode::Running:
      return "RUNNING";
    case StandMode::Stopping:
      return "STOPPING";
    case StandMode::Fault:
      return "FAULT";
  }
  return "IDLE";
}

StandModel::StandModel(program::StandLimits limits, ServoParams servo)
    : limits_(limits), servo_(servo) {}

void StandModel::clearProgram() {
  program_ = {};
  if (mode_ == StandMode::Ready || mode_ == StandMode::Fault) mode_ = StandMode::Idle;
}

std::optional<std::string> StandModel::start() {
  if (mode_ == StandMode::Running || mode_ == StandMode::Stopping) return "already running";
  if (program_.harmonics.empty() && !program_.waveform) return "no program loaded";
  const auto violations = programViolations(program_, limits_);
  if (!violations.empty()) return violations.front();
  mode_ = StandMode::Running;
  runStart_ = t_;
  faulted_ = holding_ = false;
  return std::nullopt;
}

void StandModel::stop() {
  if (mode_ != StandMode::Running) return;
  mode_ = StandMode::Stopping;
  stopStart_ = t_;
}

void StandModel::emergencyStop() {
  holding_ = true;
  command_ = angle_;
  rate_ = 0.0;
  mode_ = StandMode::Fault;
}

double StandModel::encoder_deg() const {
  const double q = servo_.encoderStep_deg;
  return q > 0 ? std::round(angle_ / q) * q : angle_;
}

// The command: the program, faded out by a cosine over stopRamp_s once stopping.
double StandModel::target() const {
  if (holding_) return command_;
  if (mode_ != StandMode::Running && mode_ != StandMode::Stopping) return 0.0;
  double angle = program::evaluate(program_, t_ - runStart_).angle_deg;
  if (mode_ == StandMode::Stopping) {
    const double u = std::clamp((t_ - stopStart_) / servo_.stopRamp_s, 0.0, 1.0);
    angle *= 0.5 * (1.0 + std::cos(std::numbers::pi * u));
  }
  return angle;
}

void StandModel::servo(double dt, StandEvents& events) {
  const double wn = 2 * std::numbers::pi * servo_.naturalFrequency_hz;
  command_ = target();
  double acc = wn * wn * (command_ - angle_) - 2 * servo_.damping * wn * rate_;
  const double accMax = limits_.maxAcc_dps2 * kSaturationMargin,
               rateMax = limits_.maxRate_dps * kSaturationMargin;
  if (std::fabs(acc) > accMax && !holding_)
    events.limitHit = true, acc = std::clamp(acc, -accMax, accMax);
  rate_ += acc * dt;
  if (std::fabs(rate_) > rateMax)
    events.limitHit = true, rate_ = std::clamp(rate_, -rateMax, rateMax);
  angle_ += rate_ * dt;
  const double angleMax = limits_.maxAngle_deg * 1.05;
  if (std::fabs(angle_) > angleMax)
    events.limitHit = true, angle_ = std::clamp(angle_, -angleMax, angleMax), rate_ = 0;
}

StandEvents StandModel::step(double dt) {
  StandEvents events;
  t_ += dt;
  if (faultPending_ && (mode_ == StandMode::Running || mode_ == StandMode::Stopping)) {
    faultPending_ = false;
    faulted_ = events.fault = true;
    if (mode_ == StandMode::Running) stop();
  }
  servo(dt, events);
  if (mode_ == StandMode::Running && t_ - runStart_ >= program_.duration_s) {
    mode_ = StandMode::Ready;
    events.finished = true;
  } else if (mode_ == StandMode::Stopping && t_ - stopStart_ >= servo_.stopRamp_s &&
             std::fabs(rate_) < 0.05) {
    mode_ = faulted_ ? StandMode::Fault : StandMode::Ready;
    events.stopped = true;
  }
  return events;
}

}  // namespace rb::hw
