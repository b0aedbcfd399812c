#include "drivers/stand.h"

#include "stand/program_check.h"

namespace rb::hw {

QString standStateName(StandState s) {
  switch (s) {
    case StandState::Disconnected:
      return "disconnected";
    case StandState::Idle:
      return "idle";
    case StandState::Ready:
      return "ready";
    case StandState::Running:
      return "running";
    case StandState::Stopping:
      return "stopping";
    case StandState::Fault:
      return "fault";
  }
  return "disconnected";
}

QStringList Stand::checkProgram(const program::StandProgram& p) const {
  if (!limits_) return {"the stand's limits are not known (open the stand first)"};
  QStringList out;
  for (const auto& v : programViolations(p, *limits_)) out << QString::fromStdString(v);
  return out;
}

void Stand::setState(StandState s) {
  if (s == state_) return;
  state_ = s;
  emit stateChanged(s);
}

}  // namespace rb::hw
