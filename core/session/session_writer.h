#pragma once
// Recording into a .rbsession file. The writer owns its own SQLite connection, created on the
// thread that calls create()/openForAppend(); use the writer only from that thread (e.g. the
// recorder's worker thread). The file is in WAL mode while open and is committed so often that
// a kill -9 loses at most WriterOptions::commitInterval_ms of samples:
//  - samples are buffered per stream and written as chunks (CRC-32 each);
//  - a commit happens on append() as soon as the uncommitted data spans commitInterval_ms of
//    host time or is that old by the wall clock, on the writer's own QTimer when the thread runs
//    a Qt event loop, and on poll() (call it at least every commitInterval_ms when the thread has
//    no event loop and samples may stop arriving).
// A write error (disk full, file size limit) stops the writer: append() returns false from then
// on, failure() says why, onFailure is called once, and everything committed before stays valid.
// close() ends the session: flushes, checkpoints, leaves WAL mode and seals the file with a
// whole-file CRC-32 (docs/session-format.md). The destructor closes a writer not yet closed.
// A writer holds the session's LiveLock (live_lock.h) from creation or reopening until closed.
#include <QString>
#include <functional>
#include <memory>
#include <span>

#include "session/live_lock.h"
#include "session/session_types.h"

namespace rb::session {

struct WriterOptions {
  QString actor;               // who records (audit trail); default: the operator
  int commitInterval_ms = 50;  // 1..100
  double chunkSpan_s = 0.05;   // a chunk closes when it spans this much host time
  int maxChunkSamples = 4096;  // ... or holds this many samples
  qint64 maxFileBytes = 0;     // > 0: stop (as on a full disk) before the file grows past this
  std::function<void(const QString&)> onFailure;  // called once, on the writer's thread
};

using StreamId = qint64;
using RunId = qint64;

class SessionWriter {
 public:
  // A new session file; throws SessionError if it exists or cannot be created.
  static std::unique_ptr<SessionWriter> create(const QString& path, const SessionMetadata& metadata,
                                               const WriterOptions& options = {});
  // The same on a file claimed ahead with LiveLock::claimNew (e.g. on the thread that starts a
  // recording, so that a taken path is refused before anything runs).
  static std::unique_ptr<SessionWriter> create(LiveLock claim, const SessionMetadata& metadata,
                                               const WriterOptions& options = {});
  // An existing, closed session, to add analyses, protocol records and audit entries (QA
  // review); the file is resealed on close(). Throws SessionError if it is not a usable session
  // or a writer holds it (live). A session left unclosed (its writer died) is recovered: runs
  // left running become interrupted and end at the last sample the file holds.
  static std::unique_ptr<SessionWriter> openForAppend(const QString& path,
                                                      const WriterOptions& options = {});
  ~SessionWriter();
  SessionWriter(const SessionWriter&) = delete;
  SessionWriter& operator=(const SessionWriter&) = delete;

  const QString& path() const;
  const QString& sessionId() const;

  // Replaces the metadata (keeps id, creation time and software), audited.
  void updateMetadata(const SessionMetadata& metadata);

  StreamId addStream(const StreamSpec& spec);  // throws SessionError if the name is taken
  // Samples with host timestamps (seconds, increasing within a stream). Throws SessionError on
  // misuse (unknown stream, sizes differ, non-finite or decreasing time); returns false once
  // the writer has failed.
  bool append(StreamId stream, std::span<const double> time_s, std::span<const double> value);
  bool append(StreamId stream, double time_s, double value);

  RunId beginRun(RunKind kind, const QString& name, const QJsonObject& program, double start_s);
  void endRun(RunId run, RunStatus status, double end_s, const QString& detail = {});
  // A running run's start moved to when it really started (the recorder sends RUN on its health
  // tick, after the pre-roll that beginRun was given); audited.
  void setRunStart(RunId run, double start_s);

  // Stores the next revision of (runId, kind); returns its id.
  qint64 storeAnalysis(const NewAnalysis& analysis);
  void recordProtocol(const ProtocolRecord& protocol);
  void audit(const QString& action, const QString& detail);

  void flush();  // writes buffered samples as chunks and commits now
  void poll();   // commits if due
  void close();  // flush, finish and seal; idempotent. Runs still running become interrupted.

  bool failed() const;
  QString failure() const;

  struct Impl;

 private:
  explicit SessionWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> d_;
};

}  // namespace rb::session
