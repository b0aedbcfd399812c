#include "recorder/test_lifecycle.h"

#include <QTimer>
#include <cmath>

namespace rb::hw {

TestLifecycle::TestLifecycle(QObject* parent)
    : QObject(parent), store_(std::make_unique<SessionStore>()) {
  connect(store_.get(), &SessionStore::failed, this, &TestLifecycle::onSessionFailed);
}

TestLifecycle::~TestLifecycle() {
  recorder_.reset();  // stops a live run and joins the recorder's thread, the store still open
  store_.reset();     // seals the session and joins the store's thread
}

// The record grows on this (the GUI) thread block by block: a vector doubling past 2^19 samples
// copies ~30 MB into fresh pages there, a 150-200 ms stall of every frame (measured). Room for
// the whole run, made before it starts, is only address space until samples fill it.
void TestLifecycle::reserveRecord(const RunRequest& request) {
  const RecorderConfig& c = request.config;
  // Device seconds: pre-roll, the program, the stop ramp, and a margin for a late stop.
  const double seconds = 1.05 * (c.preRoll_s + c.program.duration_s + c.stopRamp_s) + 2.0;
  auto count = [seconds](double rate_hz) {
    // A rate or duration that makes no sense reserves nothing (the vectors grow as before).
    const double n = seconds * rate_hz;
    return std::isfinite(n) && n > 0 && n < 1e9 ? static_cast<std::size_t>(n) : 0;
  };
  record_.reference.reserve(count(c.feedbackRate_hz));
  if (request.sensor) record_.device.reserve(count(1.05 * request.sensor->nominalRate_hz()));
}

bool TestLifecycle::startRun(RunRequest request, QString* why) {
  auto refuse = [why](const QString& reason) {
    if (why) *why = reason;
    return false;
  };
  if (live_) return refuse(tr("another run is live: %1").arg(record_.name));
  intoSession_ = !request.sink;
  if (intoSession_ && !store_->isOpen()) return refuse(tr("the test's session is not open"));
  if (intoSession_ && store_->hasFailed()) return refuse(tr("the test's session file has failed"));
  auto sink = intoSession_ ? store_->makeSink(request.kind, request.name) : std::move(request.sink);
  recorder_.reset();  // the previous run's, already finished
  record_ = {};
  record_.kind = request.kind;
  record_.name = request.name;
  record_.runStart_s = request.config.preRoll_s;
  reserveRecord(request);
  runBefore_ = store_->lastRunId();
  recorder_ = std::make_unique<Recorder>(std::move(request.stand), std::move(request.sensor),
                                         std::move(sink));
  connect(recorder_.get(), &Recorder::liveData, this, &TestLifecycle::onLiveData);
  connect(recorder_.get(), &Recorder::progress, this, &TestLifecycle::progress);
  connect(recorder_.get(), &Recorder::healthEvent, this, [this](const RunEvent& e) {
    record_.events.push_back(e);
    emit healthEvent(e);
  });
  connect(recorder_.get(), &Recorder::finished, this, &TestLifecycle::onFinished);
  live_ = true;
  recorder_->start(request.config);
  emit liveChanged(true);
  return true;
}

void TestLifecycle::stopRun(const QString& reason) {
  if (live_) recorder_->abort(reason);
}

void TestLifecycle::endRunEarly(const QString& reason) {
  if (live_) recorder_->endProgram(reason);
}

void TestLifecycle::onLiveData(const LiveBlockPtr& block) {
  // When RUN went is known live from the first block after it (an adaptive stop cuts whole
  // periods from there).
  if (block->progress.runStart_s > 0.0) record_.runStart_s = block->progress.runStart_s;
  record_.reference.insert(record_.reference.end(), block->reference.begin(),
                           block->reference.end());
  record_.device.insert(record_.device.end(), block->device.begin(), block->device.end());
  record_.hrm.insert(record_.hrm.end(), block->hrm.begin(), block->hrm.end());
  emit liveData(block);
}

void TestLifecycle::onFinished(const RecorderResult& result) {
  record_.result = result;
  record_.runStart_s = result.runStart_s;  // when RUN went (the request said when it was due)
  // A run that failed before recording began never reached the session.
  if (intoSession_ && store_->lastRunId() != runBefore_) record_.runId = store_->lastRunId();
  live_ = false;
  // The recorder is released later, from the event loop, not inside its own signal.
  QTimer::singleShot(0, this, [this] {
    if (!live_) recorder_.reset();
  });
  emit liveChanged(false);
  emit runFinished(result);
}

void TestLifecycle::onSessionFailed(const QString& reason) {
  if (live_ && intoSession_) recorder_->abort(reason);
  emit fault(reason);
}

}  // namespace rb::hw
