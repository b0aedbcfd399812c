#pragma once
// Private to session_writer.cpp: the writer's connection, per-stream sample buffers and the
// commit policy (see session_writer.h).
#include <QElapsedTimer>
#include <QSqlQuery>
#include <QTimer>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "session/session_writer.h"
#include "session/sql_util.h"

namespace rb::session {

struct StreamBuffer {
  QString name;
  qint64 nextSeq = 0;
  double lastTime_s = -INFINITY;
  std::vector<double> time_s, value;
};

struct SessionWriter::Impl {
  QString path, sessionId, actor;
  WriterOptions options;
  LiveLock lock;  // released after the connection is closed and the file sealed
  std::unique_ptr<sql::Connection> connection;
  std::optional<QSqlQuery> insertChunk;
  std::map<StreamId, StreamBuffer> streams;
  std::unique_ptr<QTimer> timer;
  bool inTransaction = false, closed = false;
  bool recovering = false;  // reopened a session whose writer died while recording
  QString failure;

  // Uncommitted data: host-time span and wall-clock age.
  bool pending = false;
  double oldestPending_s = INFINITY, newest_s = -INFINITY;
  QElapsedTimer pendingAge;

  sql::Connection& db() { return *connection; }
  void ensureTransaction();
  void commit();
  void fail(const QString& why);
  void startTimerIfEventLoop();

  void bufferSamples(StreamBuffer& stream, std::span<const double> t, std::span<const double> v);
  void writeChunk(StreamId id, StreamBuffer& stream);
  void flushBuffers();
  bool commitDue() const;
  // Runs a write; an exception from SQLite fails the writer instead of escaping.
  template <typename F>
  bool guarded(F&& write) {
    if (!failure.isEmpty() || closed) return false;
    try {
      write();
      return true;
    } catch (const SessionError& e) {
      fail(QString::fromUtf8(e.what()));
      return false;
    }
  }
  void finish();
};

}  // namespace rb::session
