#pragma once
// The one owner of a test, made by the composition root (the GUI's main, the CLI's record and
// demo): the test's session (a SessionStore on its own thread) and its one live run (a Recorder
// on its own thread, owning the drivers it was given). At most one run is live: another is
// refused while one runs. A finished recorder is released from the event loop afterwards, never
// inside its own signal. A failure of the session file stops the live run with its reason.
// Shutdown (destructor) is in order: a live run is stopped and its thread joined (the
// recorder's stop), then the session is sealed and its thread joined.
#include <QObject>
#include <memory>
#include <optional>

#include "recorder/recorder.h"
#include "recorder/session_store.h"

namespace rb::hw {

struct RunRequest {
  session::RunKind kind = session::RunKind::Dynamic;
  QString name;  // the run's name in the session
  RecorderConfig config;
  std::unique_ptr<Stand> stand;
  std::unique_ptr<AngleSensor> sensor;
  std::unique_ptr<RecordSink> sink;  // empty: into this test's session
};

// What a run recorded, gathered on the owner's thread from the recorder's live blocks (every
// sample goes through one), for fits and analyses once the run has ended.
struct RunRecord {
  session::RunKind kind = session::RunKind::Dynamic;
  QString name;
  double runStart_s = 0.0;  // recording time of RUN: the pre-roll until RUN went, then when it went
  std::vector<FeedbackSample> reference;
  std::vector<SensorSample> device;
  std::vector<HrmSample> hrm;  // HRM reports beside the device's frames (recording time)
  std::vector<RunEvent> events;
  RecorderResult result;
  std::optional<qint64> runId;  // in the session, when the run went there
};

class TestLifecycle : public QObject {
  Q_OBJECT
 public:
  explicit TestLifecycle(QObject* parent = nullptr);
  ~TestLifecycle() override;

  SessionStore& session() { return *store_; }
  // Starts a run. Returns false, with the reason in `why`, when a run is live or the session is
  // not open (and no sink was given); the drivers are then dropped unopened.
  bool startRun(RunRequest request, QString* why = nullptr);
  // A controlled stop of the live run (outcome Interrupted with `reason`); no-op when idle.
  void stopRun(const QString& reason);
  // A planned end of the live run before its program's end (an adaptive stop at a period
  // boundary): the stand stops under control as for stopRun, but the run is Completed, with
  // `reason` as its result's reason, when the stand came to rest without escalation.
  void endRunEarly(const QString& reason);
  bool runLive() const { return live_; }
  // A test is open: its session is open or a run is live.
  bool testOpen() const { return live_ || store_->isOpen(); }
  // The run that is live, or the last one that ended.
  const RunRecord& lastRun() const { return record_; }

 signals:
  void liveChanged(bool live);
  void liveData(rb::hw::LiveBlockPtr block);
  void progress(const rb::hw::RecorderProgress& progress);
  void healthEvent(const rb::hw::RunEvent& event);
  void runFinished(const rb::hw::RecorderResult& result);
  // The session file failed (an exception or a write error on the store's thread).
  void fault(const QString& reason);

 private:
  void reserveRecord(const RunRequest& request);
  void onLiveData(const LiveBlockPtr& block);
  void onFinished(const RecorderResult& result);
  void onSessionFailed(const QString& reason);

  std::unique_ptr<SessionStore> store_;
  std::unique_ptr<Recorder> recorder_;
  RunRecord record_;
  std::optional<qint64> runBefore_;  // the session's last run before the live one
  bool live_ = false, intoSession_ = false;
};

}  // namespace rb::hw
