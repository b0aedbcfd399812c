#pragma once
// The stand protocol's lines (docs/stand-protocol.md), both sides: the driver formats commands
// and parses replies, feedback and events; the emulator does the reverse. Plain C++.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "program/stand_program.h"

namespace rb::hw::wire {

// "#F,seq,t_us,angle_deg"
struct Feedback {
  std::uint32_t seq = 0;
  std::int64_t t_us = 0;
  double angle_deg = 0.0;
};
// "#E,code,text"
struct Event {
  int code = 0;
  std::string text;
};

// Event codes of the protocol.
enum EventCode : int {
  kRunStarted = 100,
  kRunFinished = 101,  // the program ended normally
  kStopped = 102,      // a controlled stop (STOP or watchdog) reached rest
  kLimitHit = 200,     // the servo met an angle/rate/acceleration limit
  kWatchdog = 201,     // no command for more than 1 s during a run: ramping down
  kEmergencyStop = 300,
  kFault = 400,  // drive fault (injected by the simulators)
};

std::string formatFeedback(const Feedback& f);
std::string formatEvent(const Event& e);
std::optional<Feedback> parseFeedback(std::string_view line);
std::optional<Event> parseEvent(std::string_view line);

// LIM? reply: "maxAngle,maxRate,maxAcc,minF,maxF"
std::string formatLimits(const program::StandLimits& l);
std::optional<program::StandLimits> parseLimits(std::string_view line);

// STAT? reply: "STATE,t_s,angle_deg,errors"
struct Status {
  std::string state;  // IDLE, READY, RUNNING, STOPPING, FAULT
  double t_s = 0.0;
  double angle_deg = 0.0;
  int errors = 0;
};
std::string formatStatus(const Status& s);
std::optional<Status> parseStatus(std::string_view line);

// The command lines that upload a program (PROG:CLR first; WAVE:DATA in chunks of 32 values).
std::vector<std::string> programCommands(const program::StandProgram& p);

// A command line split into its verb (upper-case, e.g. "PROG:HARM") and numeric arguments.
struct Command {
  std::string verb;
  std::vector<double> args;
  bool badArgument = false;
};
Command parseCommand(std::string_view line);

// Reply tags (protocol version 2): a command "@17 STOP" is answered "@17 OK", so a late reply to
// a command that timed out is recognised and never taken for another command's reply. A line
// without a tag is answered without one (version 1).
struct Tagged {
  std::optional<std::uint32_t> tag;
  std::string_view body;  // the line without its tag
};
Tagged splitTag(std::string_view line);
std::string withTag(std::uint32_t tag, std::string_view body);

// Numbers the way the protocol writes them: shortest round-trip text.
std::string number(double v);

}  // namespace rb::hw::wire
