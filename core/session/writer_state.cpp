#include "session/writer_state.h"

#include <QAbstractEventDispatcher>
#include <QSqlError>

#include "session/chunk_codec.h"

namespace rb::session {

void SessionWriter::Impl::ensureTransaction() {
  if (inTransaction) return;
  if (!db().db().transaction())
    throw SessionError(path.toStdString() + ": cannot begin a transaction: " +
                       db().db().lastError().text().toStdString());
  inTransaction = true;
}

void SessionWriter::Impl::commit() {
  if (!inTransaction) return;
  if (!db().db().commit())
    throw SessionError(path.toStdString() +
                       ": commit failed: " + db().db().lastError().text().toStdString());
  inTransaction = false;
  pending = false;
  oldestPending_s = INFINITY;
}

void SessionWriter::Impl::fail(const QString& why) {
  if (!failure.isEmpty()) return;
  failure = why;
  if (inTransaction) db().db().rollback();
  inTransaction = false;
  for (auto& [id, s] : streams) s.time_s.clear(), s.value.clear();
  if (timer) timer->stop();
  if (options.onFailure) options.onFailure(why);
}

void SessionWriter::Impl::startTimerIfEventLoop() {
  if (!QAbstractEventDispatcher::instance()) return;
  timer = std::make_unique<QTimer>();
  timer->setInterval(std::max(1, options.commitInterval_ms / 2));
  QObject::connect(timer.get(), &QTimer::timeout, [this] {
    guarded([this] {
      if (commitDue()) flushBuffers(), commit();
    });
  });
  timer->start();
}

void SessionWriter::Impl::bufferSamples(StreamBuffer& s, std::span<const double> t,
                                        std::span<const double> v) {
  s.time_s.insert(s.time_s.end(), t.begin(), t.end());
  s.value.insert(s.value.end(), v.begin(), v.end());
  s.lastTime_s = t.back();
  if (!pending) pendingAge.start();
  pending = true;
  oldestPending_s = std::min(oldestPending_s, t.front());
  newest_s = std::max(newest_s, t.back());
}

void SessionWriter::Impl::writeChunk(StreamId id, StreamBuffer& s) {
  if (s.time_s.empty()) return;
  ensureTransaction();
  const auto count = static_cast<qint64>(s.time_s.size());
  const QByteArray payload = encodeChunk(s.time_s, s.value);
  const std::uint32_t crc = chunkCrc(id, s.nextSeq, count, payload);
  if (!insertChunk) {
    insertChunk.emplace(db().db());
    insertChunk->prepare(QStringLiteral(
        "INSERT INTO chunks (stream_id, seq, sample_count, first_s, last_s, payload, crc32)"
        " VALUES (?, ?, ?, ?, ?, ?, ?)"));
  }
  QSqlQuery& q = *insertChunk;
  q.bindValue(0, id);
  q.bindValue(1, s.nextSeq);
  q.bindValue(2, count);
  q.bindValue(3, s.time_s.front());
  q.bindValue(4, s.time_s.back());
  q.bindValue(5, payload);
  q.bindValue(6, static_cast<qint64>(crc));
  if (!q.exec())
    throw SessionError(path.toStdString() + ": cannot store chunk " + std::to_string(s.nextSeq) +
                       " of stream '" + s.name.toStdString() +
                       "': " + q.lastError().text().toStdString());
  ++s.nextSeq;
  s.time_s.clear();
  s.value.clear();
}

void SessionWriter::Impl::flushBuffers() {
  for (auto& [id, s] : streams) writeChunk(id, s);
}

bool SessionWriter::Impl::commitDue() const {
  if (!pending) return false;
  const double interval_s = options.commitInterval_ms / 1000.0;
  return newest_s - oldestPending_s >= interval_s ||
         pendingAge.elapsed() >= options.commitInterval_ms;
}

}  // namespace rb::session
