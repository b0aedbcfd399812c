#include "session/chunk_scan.h"

#include <QSqlError>

namespace rb::session {
namespace {

// Bound on stepping row by row past damage when the largest id cannot be read either: more
// rows than a dozen lost pages hold.
constexpr qint64 kMaxConsecutiveUnreadable = 2000;

const QString kColumns =
    // NOT INDEXED: walk the table's own b-tree by id; the (stream_id, seq) index may be damaged.
    QStringLiteral(
        "SELECT id, stream_id, seq, sample_count, first_s, last_s, payload, crc32"
        " FROM chunks NOT INDEXED");

StoredChunk rowToChunk(const QSqlQuery& q) {
  return {q.value(0).toLongLong(),  q.value(1).toLongLong(), q.value(2).toLongLong(),
          q.value(3).toLongLong(),  q.value(4).toDouble(),   q.value(5).toDouble(),
          q.value(6).toByteArray(), q.value(7).toLongLong()};
}

QString streamFilter(std::optional<qint64> streamId) {
  return streamId ? QStringLiteral(" AND stream_id = %1").arg(*streamId) : QString();
}

// Sequential scan from id > after; returns false on a read error, with the last id read.
bool scanFrom(QSqlQuery& q, qint64& after, const std::function<void(const StoredChunk&)>& visit,
              QString* error) {
  q.bindValue(0, after);
  if (!q.exec()) {
    *error = q.lastError().text();
    return false;
  }
  while (q.next()) {
    const StoredChunk chunk = rowToChunk(q);
    after = chunk.id;
    visit(chunk);
  }
  if (q.lastError().isValid()) {
    *error = q.lastError().text();
    return false;
  }
  return true;
}

}  // namespace

void scanChunks(sql::Connection& c, std::optional<qint64> streamId,
                const std::function<void(const StoredChunk&)>& visit, QStringList& problems) {
  QSqlQuery q(c.db());
  q.setForwardOnly(true);
  if (!q.prepare(kColumns + QStringLiteral(" WHERE id > ?") + streamFilter(streamId) +
                 QStringLiteral(" ORDER BY id"))) {
    problems << QStringLiteral("chunks cannot be read (%1)").arg(q.lastError().text());
    return;
  }
  qint64 after = 0;
  QString error;
  std::optional<qint64> lastId;
  qint64 failedAt = -1, consecutive = 0;
  while (!scanFrom(q, after, visit, &error)) {
    if (!lastId) {
      problems << QStringLiteral("chunks after id %1 cannot be read (%2); recovering row by row")
                      .arg(after)
                      .arg(error);
      QSqlQuery last(c.db());
      lastId = last.exec(QStringLiteral("SELECT max(id) FROM chunks")) && last.next()
                   ? last.value(0).toLongLong()
                   : after + kMaxConsecutiveUnreadable;
    }
    consecutive = failedAt == after ? consecutive + 1 : 1;
    failedAt = ++after;  // step over the row (or page) that failed
    if (after >= *lastId || consecutive > kMaxConsecutiveUnreadable) {
      if (after < *lastId)
        problems << QStringLiteral("gave up recovering chunks after id %1").arg(after);
      return;
    }
  }
}

bool validateChunk(const StoredChunk& chunk, DecodedChunk& out, QString* why) {
  if (chunk.count < 1 || !decodeChunk(chunk.payload, chunk.count, out)) {
    *why = QStringLiteral("payload of %1 bytes does not hold %2 samples")
               .arg(chunk.payload.size())
               .arg(chunk.count);
    return false;
  }
  if (chunkCrc(chunk.streamId, chunk.seq, chunk.count, chunk.payload) != chunk.crc) {
    *why = QStringLiteral("CRC-32 mismatch");
    return false;
  }
  for (std::size_t i = 1; i < out.time_s.size(); ++i)
    if (!(out.time_s[i] > out.time_s[i - 1])) {
      *why = QStringLiteral("host time not increasing at sample %1").arg(i);
      return false;
    }
  if (out.time_s.front() != chunk.first_s || out.time_s.back() != chunk.last_s) {
    *why = QStringLiteral("first/last time columns disagree with the payload");
    return false;
  }
  return true;
}

}  // namespace rb::session
