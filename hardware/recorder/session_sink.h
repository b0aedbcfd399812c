#pragma once
// A recording straight into a .rbsession (core/session): the streams "stand" (reference = the
// stand's feedback angle) and "sensor" (device = the sensor's roll), one dynamic run carrying
// its program, events in the audit trail, and the run's end status (an interrupted run is
// marked interrupted). The file is created exclusively in the constructor (throws SessionError
// when the path is taken, so a second recording onto it is refused before anything runs); the
// writer is created on it in begin(), on the recorder's thread, as SQLite requires; the session
// is sealed in finish(). A sink never begun removes the empty file it claimed.
#include <memory>

#include "recorder/record_sink.h"
#include "session/live_lock.h"
#include "session/session_types.h"

namespace rb::session {
class SessionWriter;
}

namespace rb::hw {

class SessionSink : public RecordSink {
 public:
  explicit SessionSink(QString path, session::SessionMetadata metadata = {});
  ~SessionSink() override;
  void begin(const RunHeader& header) override;
  void appendReference(const std::vector<FeedbackSample>& samples) override;
  void appendDevice(const std::vector<SensorSample>& samples) override;
  void appendEvent(const RunEvent& event) override;
  void checkpoint() override;
  void finish(RunOutcome outcome, const QString& reason) override;
  QString location() const override { return path_; }

 private:
  QString path_;
  session::SessionMetadata metadata_;
  session::LiveLock claim_;  // until begin() hands it to the writer
  std::unique_ptr<session::SessionWriter> writer_;
  qint64 stand_ = 0, sensor_ = 0, run_ = 0;
  double last_s_ = 0.0;
};

}  // namespace rb::hw
