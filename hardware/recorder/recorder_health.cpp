// The recorder's clock: run sequencing, health checks, live blocks, faults and the end.
#include "recorder/recorder_worker.h"

#include <algorithm>

#include "timing/host_clock.h"

namespace rb::hw {
namespace {

constexpr double kCheckpoint_s = 0.25;  // host seconds between sink checkpoints
constexpr double kLiveSpacing_s = 0.040;  // live blocks at most 25 Hz
// In compressed time a few device periods last only milliseconds of host time, less than the
// host's scheduling jitter: a sensor counts as silent only after this much host time as well.
constexpr double kMinSilentHost_s = 0.1;

}  // namespace

void RecorderWorker::onHealthTick() {
  const double now = deviceNow();
  if (phase_ == Phase::PreRoll && now >= runStartRecord_) {
    phase_ = Phase::Running;
    stand_->run();
  }
  if (phase_ == Phase::Finishing && now >= phaseDeadline_) return finish(RunOutcome::Completed, {});
  if (phase_ == Phase::Stopping && now >= phaseDeadline_)
    return finish(RunOutcome::Interrupted, faultReason_ + " (the stand did not report rest in time)");
  if (phase_ == Phase::Running || phase_ == Phase::PreRoll) {
    const double timeout = std::max({config_.sensorTimeout_s, 3.0 / sensor_->nominalRate_hz(),
                                     kMinSilentHost_s * config_.speed});
    const double silent = now - std::max(lastSensorSample_, 0.0);
    if (lastSensorSample_ > 0 && silent > timeout) fault("health", QString("no sensor frame for %1 s").arg(silent, 0, 'f', 3));
    const auto c = sensor_->counters();
    if (c.good + c.bad >= 100 && c.bad > config_.maxBadFrameShare * (c.good + c.bad))
      fault("health", QString("%1 bad frames of %2").arg(c.bad).arg(c.good + c.bad));
  }
  if (phase_ == Phase::Done) return;
  flushLive();
  if (phase_ >= Phase::PreRoll && hostNow_s() - lastCheckpoint_ >= kCheckpoint_s) {
    sink_->checkpoint();
    lastCheckpoint_ = hostNow_s();
  }
}

void RecorderWorker::flushLive() {
  // A strict rate limit: a late timer catching up must not publish two blocks at once.
  // One reading of the clock: the block's stamp is the instant the spacing was checked against.
  const double hostNow = hostNow_s();
  if (phase_ != Phase::Done && hostNow - lastLive_ < kLiveSpacing_s) return;
  lastLive_ = hostNow;
  const double now = deviceNow();
  progress_.phase = phaseName();
  progress_.runTime_s = phase_ >= Phase::Running ? now - runStartRecord_ : 0.0;
  progress_.sensor = sensor_->counters();
  if (now - rateWindowStart_ >= 1.0) {  // measured rates over about a second of device time
    const double span = now - rateWindowStart_;
    progress_.deviceRate_hz = (progress_.deviceSamples - rateDevice0_) / span;
    progress_.referenceRate_hz = (progress_.referenceSamples - rateReference0_) / span;
    rateWindowStart_ = now, rateDevice0_ = progress_.deviceSamples, rateReference0_ = progress_.referenceSamples;
  }
  live_->created_s = hostNow;
  live_->progress = progress_;
  emit liveData(std::move(live_));
  emit progress(progress_);
  live_ = std::make_shared<LiveBlock>();
}

void RecorderWorker::note(const QString& kind, const QString& text) {
  const RunEvent e{phase_ >= Phase::PreRoll ? deviceNow() : 0.0, kind, text};
  if (phase_ >= Phase::PreRoll && phase_ != Phase::Done) sink_->appendEvent(e);
  emit healthEvent(e);
}

// Any fault: a controlled stop, keep recording until the stand is at rest, then Interrupted.
void RecorderWorker::fault(const QString& kind, const QString& reason) {
  if (phase_ == Phase::Idle || phase_ == Phase::Done || phase_ == Phase::Stopping) return;
  note(kind, reason);
  if (phase_ < Phase::PreRoll) return finish(RunOutcome::Failed, reason);
  faultReason_ = reason;
  if (stand_->state() == StandState::Disconnected) return finish(RunOutcome::Interrupted, reason);
  if (phase_ == Phase::Finishing) return finish(RunOutcome::Completed, {});  // the program had ended
  if (phase_ == Phase::PreRoll) return finish(RunOutcome::Interrupted, reason);  // not moving yet
  stand_->stop();
  phase_ = Phase::Stopping;
  phaseDeadline_ = deviceNow() + config_.stopTimeout_s;
}

void RecorderWorker::finish(RunOutcome outcome, const QString& reason) {
  if (phase_ == Phase::Done) return;
  const bool recording = phase_ >= Phase::PreRoll;
  phase_ = Phase::Done;
  healthTimer_.stop();
  if (stand_->state() != StandState::Disconnected) stand_->setFeedbackRate(0);
  sensor_->close();
  if (recording) {
    sink_->finish(outcome, reason);
  }
  progress_.phase = "done";
  flushLive();
  emit finished({outcome, reason, progress_, sink_->location()});
}

}  // namespace rb::hw
