#pragma once
// SimStand's physics, shared by the in-process driver and the emulator: a servo that follows the
// program (second-order, with rate and acceleration saturation), an encoder that quantises the
// angle, the stand's limits, a controlled stop (cosine ramp of the motion to rest), an emergency
// stop, and fault injection. Plain C++; time advances only through step().
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "program/stand_program.h"

namespace rb::hw {

struct ServoParams {
  double naturalFrequency_hz = 8.0;  // bandwidth of the position loop
  double damping = 0.9;
  double encoderStep_deg = 0.001;  // encoder quantisation
  double stopRamp_s = 2.0;         // controlled stop: motion faded out over this time
};

enum class StandMode { Idle, Ready, Running, Stopping, Fault };
std::string standModeName(StandMode m);  // "IDLE", "READY", ...

// What happened during one step, for the protocol's #E events.
struct StandEvents {
  bool finished = false, stopped = false, limitHit = false, fault = false;
};

class StandModel {
 public:
  StandModel(program::StandLimits limits, ServoParams servo);
  const program::StandLimits& limits() const { return limits_; }

  void clearProgram();
  void setProgram(const program::StandProgram& p) {
    program_ = p;
    mode_ = StandMode::Ready;
  }
  const program::StandProgram& program() const { return program_; }
  // Refuses a program that breaks the limits (returns the reason) or when nothing is loaded.
  std::optional<std::string> start();
  void stop();           // controlled ramp to rest
  void emergencyStop();  // hold at once (acceleration limit ignored), mode Fault
  void injectFault() { faultPending_ = true; }

  StandEvents step(double dt_s);
  double time_s() const { return t_; }  // device time since power-up
  double runTime_s() const { return t_ - runStart_; }
  double angle_deg() const { return angle_; }  // true servo angle
  double encoder_deg() const;                  // quantised feedback
  double command_deg() const { return command_; }
  StandMode mode() const { return mode_; }

 private:
  double target() const;
  void servo(double dt, StandEvents& events);
  program::StandLimits limits_;
  ServoParams servo_;
  program::StandProgram program_;
  StandMode mode_ = StandMode::Idle;
  double t_ = 0, runStart_ = 0, stopStart_ = 0, stopFrom_ = 1.0;
  double angle_ = 0, rate_ = 0, command_ = 0;
  bool faultPending_ = false, faulted_ = false, holding_ = false;
};

}  // namespace rb::hw
