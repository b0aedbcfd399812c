#pragma once
// The test's session file, written on a thread of its own: one SessionWriter for the whole test
// (linearity runs, trial runs and the dynamic run), reached from the recorders' threads through
// queued calls, so neither the GUI thread nor a recorder ever waits on the disk.
// Runs share one reference stream ("stand") and one device stream ("sensor"): each run's
// samples are put on the session's time line after the previous run, its window recorded.
#include <QObject>
#include <QThread>
#include <memory>

#include "recorder/record_sink.h"
#include "session/session_writer.h"

namespace rb::ui {

class SessionStoreWorker;

class SessionStore : public QObject {
  Q_OBJECT
 public:
  SessionStore(QObject* parent = nullptr);
  ~SessionStore() override;  // closes the file and joins the thread

  // Creates the file; throws session::SessionError (from the store's thread) on failure.
  void create(const QString& path, const session::SessionMetadata& metadata);
  bool isOpen() const { return open_; }
  QString path() const { return path_; }
  // A sink for one Recorder run, writing into this store as a run of `kind`.
  std::unique_ptr<hw::RecordSink> makeSink(session::RunKind kind, const QString& runName);
  // Stores an analysis (e.g. the linearity table) of a run; returns its id.
  qint64 storeAnalysis(const session::NewAnalysis& analysis);
  // The id of the last run a sink began (after that run has finished).
  std::optional<qint64> lastRunId() const;
  // Flushes, seals and closes; runs still running become interrupted. Idempotent.
  void close();

 private:
  QThread thread_;
  SessionStoreWorker* worker_ = nullptr;
  QString path_;
  bool open_ = false;
};

}  // namespace rb::ui
