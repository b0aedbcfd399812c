#pragma once
// A test's session file, written on a thread of its own: one SessionWriter for the whole test
// (linearity runs, trial runs and the dynamic run), reached from the recorders' threads through
// the one SessionSink, so neither the owner's (GUI) thread nor a recorder waits on the disk.
// Runs share one reference stream ("stand") and one device stream ("sensor"); the first run
// keeps its own times and each later one is put on the session's time line after the previous.
// Every call returns at once and ends in a signal on the owner's thread; what the writer throws
// is reported by failed() (never thrown across threads).
#include <QObject>
#include <QThread>
#include <memory>
#include <optional>

#include "recorder/record_sink.h"
#include "session/session_types.h"

namespace rb::hw {

class SessionStoreWorker;

class SessionStore : public QObject {
  Q_OBJECT
 public:
  explicit SessionStore(QObject* parent = nullptr);
  ~SessionStore() override;  // closes the file (on its thread) and joins the thread

  // Creates the file (which must not exist): created(path, id) or failed(reason).
  void create(const QString& path, const session::SessionMetadata& metadata);
  // Replaces the metadata (audited); for edits made after the file was created.
  void updateMetadata(const session::SessionMetadata& metadata);
  // Stores an analysis (e.g. the linearity table): analysisStored(id) or failed(reason).
  void storeAnalysis(const session::NewAnalysis& analysis);
  // Flushes, seals and closes; runs still running become interrupted: closed(path).
  void close();

  // For tests (like QGroundControl's MockLink::injectError): the store's thread behaves as if
  // the writer had thrown `what`, with everything that follows from it.
  void injectFailure(const QString& what);

  bool isOpen() const { return open_; }  // create() called and close() not yet
  bool hasFailed() const { return failed_; }
  QString path() const { return path_; }
  // The one sink of a Recorder run into this session, as a run of `kind`.
  std::unique_ptr<RecordSink> makeSink(session::RunKind kind, const QString& runName);
  // The id of the last run a sink ended (set before the recorder reports the run's end).
  std::optional<qint64> lastRunId() const;

 signals:
  void created(const QString& path, const QString& sessionId);
  void analysisStored(qint64 id);
  void closed(const QString& path);
  void failed(const QString& reason);

 private:
  template <typename Work>
  void post(Work work);

  QThread thread_;
  SessionStoreWorker* worker_ = nullptr;
  QString path_;
  bool open_ = false, failed_ = false;
};

}  // namespace rb::hw
