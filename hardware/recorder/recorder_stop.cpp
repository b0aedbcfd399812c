// The recorder's faults and its stop escalation (DESIGN.md 4), and the end of a run.
#include "recorder/recorder_worker.h"
#include "timing/host_clock.h"

namespace rb::hw {
namespace {

constexpr double kStopPoll_s = 0.1;  // STAT? while stopping, host seconds

}  // namespace

// Any fault: stop the stand under control, keep recording until it is at rest, then Interrupted.
void RecorderWorker::fault(const QString& kind, const QString& reason) {
  if (phase_ == Phase::Idle || phase_ == Phase::Done || phase_ == Phase::Stopping ||
      phase_ == Phase::EmergencyStop)
    return;
  note(kind, reason);
  if (phase_ < Phase::Starting) return finish(RunOutcome::Failed, reason);
  faultReason_ = reason;
  if (stand_->state() == StandState::Disconnected) return finish(RunOutcome::Interrupted, reason);
  if (phase_ == Phase::Finishing)
    return finish(RunOutcome::Completed, {});  // the program had ended
  if (phase_ < Phase::Running) return finish(RunOutcome::Interrupted, reason);  // RUN not sent yet
  beginStop();
}

void RecorderWorker::endProgram(const QString& reason) {
  if (phase_ != Phase::Running) return;
  note("stand", tr("planned end of the program: %1").arg(reason));
  plannedEnd_ = true;
  faultReason_ = reason;
  beginStop();
}

void RecorderWorker::stoppedAtRest() {
  finish(plannedEnd_ ? RunOutcome::Completed : RunOutcome::Interrupted, faultReason_);
}

void RecorderWorker::beginStop() {
  phase_ = Phase::Stopping;
  stopSent_ = hostNow_s();
  stoppingSeen_ = false;
  stand_->stop();
  if (phase_ != Phase::Stopping) return;  // an in-process stand may already be at rest
  lastPoll_ = hostNow_s();
  stand_->requestStatus();
}

// STOP not followed by STOPPING within stoppingTimeout_s, or by rest within the ramp plus
// restMargin_s: ESTOP. ESTOP not confirmed within stoppingTimeout_s: nothing more the host can do.
void RecorderWorker::checkStop() {
  const double now = hostNow_s();
  if (now - lastPoll_ >= kStopPoll_s) {
    lastPoll_ = now;
    stand_->requestStatus();
    if (phase_ == Phase::Done) return;
  }
  if (phase_ == Phase::EmergencyStop) {
    if (now - estopSent_ > config_.stoppingTimeout_s)
      finish(RunOutcome::Interrupted,
             tr("%1 (the stand did not confirm the emergency stop)").arg(faultReason_));
    return;
  }
  if (stand_->state() == StandState::Stopping) stoppingSeen_ = true;
  const double since = now - stopSent_;
  if (!stoppingSeen_ && since > config_.stoppingTimeout_s)
    return escalate(
        tr("the stand did not report STOPPING within %1 s of STOP").arg(config_.stoppingTimeout_s));
  const double restMargin = config_.restMargin_s;
  if (since > config_.stopRamp_s / config_.speed + restMargin)
    escalate(tr("the stand did not reach rest within the stop ramp + %1 s").arg(restMargin));
}

void RecorderWorker::escalate(const QString& why) {
  note("fault", tr("%1: ESTOP").arg(why));
  faultReason_ = tr("%1; %2: emergency stop").arg(faultReason_, why);
  phase_ = Phase::EmergencyStop;
  estopSent_ = lastPoll_ = hostNow_s();
  stand_->emergencyStop();
}

void RecorderWorker::finish(RunOutcome outcome, const QString& reason) {
  if (phase_ == Phase::Done) return;
  QString why = reason;
  if (outcome == RunOutcome::Completed &&
      (progress_.deviceSamples == 0 || progress_.referenceSamples == 0)) {
    outcome = RunOutcome::Interrupted;  // a run without data of both streams proves nothing
    why = progress_.deviceSamples == 0 ? tr("no device data was recorded")
                                       : tr("no stand feedback was recorded");
  }
  const bool recording = phase_ >= Phase::Starting;
  phase_ = Phase::Done;
  healthTimer_.stop();
  if (stand_->state() != StandState::Disconnected) stand_->setFeedbackRate(0);
  sensor_->close();
  if (recording) sink_->finish(outcome, why);
  progress_.phase = "done";
  flushLive();
  emit finished({outcome, why, progress_, sink_->location(), runStartRecord_});
}

}  // namespace rb::hw
