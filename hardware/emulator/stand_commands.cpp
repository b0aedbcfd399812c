// The emulated stand's command interpreter (docs/stand-protocol.md).
#include "emulator/device_emulator.h"
#include "stand/stand_wire.h"

namespace rb::hw {
namespace {

std::string error(int code, const std::string& text) {
  return "ERR," + std::to_string(code) + "," + text;
}

}  // namespace

std::string DeviceEmulator::programCommand(const std::string& verb, const std::vector<double>& a) {
  auto& p = upload_;
  if (verb == "PROG:CLR") return p = {}, "OK";
  if (verb == "PROG:DATA" || verb == "PROG:WAVE:DATA") {
    if (a.empty()) return error(-109, "missing parameter");
    if (!p.waveform) p.waveform = program::Waveform{};
    p.waveform->angle_deg.insert(p.waveform->angle_deg.end(), a.begin(), a.end());
    return "OK";
  }
  if (verb == "PROG:HARM") {
    if (a.size() != 3) return error(-109, "expected f,a,phi");
    p.harmonics.push_back({a[0], a[1], a[2]});
    return "OK";
  }
  if (a.size() != 1) return error(-109, "expected one value");
  if (verb == "PROG:RAMP") return p.ramp_s = a[0], "OK";
  if (verb == "PROG:DUR") return p.duration_s = a[0], "OK";
  if (verb == "PROG:WAVE:RATE") {
    if (!p.waveform) p.waveform = program::Waveform{};
    p.waveform->rate_hz = a[0];
    return "OK";
  }
  return error(-113, "undefined header");
}

std::string DeviceEmulator::reply(const std::string& line) {
  const auto c = wire::parseCommand(line);
  if (c.badArgument) return errors_.push_back(-104), error(-104, "data type error");
  const bool moving = model_->mode() == StandMode::Running || model_->mode() == StandMode::Stopping;
  if (c.verb == "*IDN?") return "ROLLBENCH,EMUSTAND,EMU-0001,1.0";
  if (c.verb == "*RST") {
    model_->stop();
    model_->clearProgram();
    upload_ = {};
    feedbackHz_ = 0;
    return "OK";
  }
  if (c.verb == "SYST:ERR?") {
    if (errors_.empty()) return "0,\"No error\"";
    const int code = errors_.front();
    errors_.erase(errors_.begin());
    return std::to_string(code) + ",\"error\"";
  }
  if (c.verb == "LIM?") return wire::formatLimits(model_->limits());
  if (c.verb == "STAT?")
    return wire::formatStatus({standModeName(model_->mode()), moving ? model_->runTime_s() : 0.0,
                               model_->encoder_deg(), static_cast<int>(errors_.size())});
  if (c.verb == "FEED") {
    if (c.args.size() != 1 || c.args[0] < 0 || c.args[0] > 10000)
      return errors_.push_back(-222), error(-222, "rate out of range");
    feedbackHz_ = c.args[0];
    nextFeedback_ = simTime_;
    return "OK";
  }
  if (c.verb == "STOP" || c.verb == "ESTOP") {
    if (stats_.sensorDisconnectAt_s && !stats_.stopAfterDisconnect_s)
      stats_.stopAfterDisconnect_s = runTime() - *stats_.sensorDisconnectAt_s;
    if (!stats_.standStopAt_s) stats_.standStopAt_s = runTime();
    if (c.verb == "STOP" && options_.faults.ignoreStop) return "OK";  // acknowledged, not obeyed
    if (c.verb == "STOP") return model_->stop(), "OK";
    model_->emergencyStop();
    write(stand_, wire::formatEvent({wire::kEmergencyStop, "emergency stop"}) + "\n");
    return "OK";
  }
  if (c.verb == "RUN") {
    if (moving) return errors_.push_back(-221), error(-221, "already running");
    model_->setProgram(upload_);
    if (const auto why = model_->start()) return errors_.push_back(-221), error(-221, *why);
    runSeen_ = true;
    write(stand_, wire::formatEvent({wire::kRunStarted, "run started"}) + "\n");
    return "OK";
  }
  if (c.verb.rfind("PROG:", 0) == 0) {
    if (moving) return errors_.push_back(-221), error(-221, "running");
    const auto r = programCommand(c.verb, c.args);
    if (r != "OK") errors_.push_back(-109);
    return r;
  }
  errors_.push_back(-113);
  return error(-113, "undefined header");
}

}  // namespace rb::hw
