#include "session/content_digest.h"

#include <QCryptographicHash>
#include <QSqlError>
#include <QtEndian>

#include "session/session_types.h"

namespace rb::session {
namespace {

// The field encodings of docs/session-format.md: I = 8-byte little-endian integer,
// R = 8-byte little-endian IEEE-754 double (NULL: eight 0xff bytes), T/B = I(length) + bytes.
class DigestStream {
 public:
  void integer(qint64 v) {
    char bytes[8];
    qToLittleEndian(v, bytes);
    hash_.addData(QByteArrayView(bytes, 8));
  }
  void real(const QVariant& v) {
    if (v.isNull()) return hash_.addData(QByteArray(8, '\xff'));
    char bytes[8];
    qToLittleEndian(v.toDouble(), bytes);
    hash_.addData(QByteArrayView(bytes, 8));
  }
  void bytes(const QByteArray& b) {
    integer(b.size());
    hash_.addData(b);
  }
  void text(const QVariant& v) { bytes(v.toString().toUtf8()); }
  QString hex() const { return QString::fromLatin1(hash_.result().toHex()); }

 private:
  QCryptographicHash hash_{QCryptographicHash::Sha256};
};

// Forward-only: the chunk table may be far larger than memory.
QSqlQuery select(sql::Connection& c, const QString& statement, const QVariantList& values = {}) {
  QSqlQuery q(c.db());
  q.setForwardOnly(true);
  if (!q.prepare(statement))
    throw SessionError(c.path().toStdString() +
                       ": content digest: " + q.lastError().text().toStdString());
  for (const auto& v : values) q.addBindValue(v);
  if (!q.exec())
    throw SessionError(c.path().toStdString() +
                       ": content digest: " + q.lastError().text().toStdString());
  return q;
}

void finished(sql::Connection& c, const QSqlQuery& q) {
  if (q.lastError().isValid())
    throw SessionError(c.path().toStdString() +
                       ": content digest: " + q.lastError().text().toStdString());
}

// The test's metadata and the session's identity; not the file state (rb.state and the like).
void addMetadata(sql::Connection& c, DigestStream& s) {
  QSqlQuery q =
      select(c, QStringLiteral("SELECT key, value FROM metadata WHERE substr(key, 1, 3) <> 'rb.'"
                               " OR key IN ('rb.session_id', 'rb.created_utc') ORDER BY key"));
  while (q.next()) s.text(QStringLiteral("metadata")), s.text(q.value(0)), s.text(q.value(1));
  finished(c, q);
}

void addStreams(sql::Connection& c, DigestStream& s) {
  QSqlQuery q =
      select(c, QStringLiteral("SELECT id, name, role, unit, source, nominal_rate_hz, created_utc"
                               " FROM streams ORDER BY id"));
  while (q.next()) {
    s.text(QStringLiteral("stream"));
    s.integer(q.value(0).toLongLong());
    for (int i : {1, 2, 3, 4}) s.text(q.value(i));
    s.real(q.value(5));
    s.text(q.value(6));
  }
  finished(c, q);
}

void addRuns(sql::Connection& c, DigestStream& s) {
  QSqlQuery q =
      select(c, QStringLiteral("SELECT id, kind, name, program_json, start_s, end_s, started_utc,"
                               " ended_utc, status, status_detail FROM runs ORDER BY id"));
  while (q.next()) {
    s.text(QStringLiteral("run"));
    s.integer(q.value(0).toLongLong());
    for (int i : {1, 2, 3}) s.text(q.value(i));
    s.real(q.value(4)), s.real(q.value(5));
    for (int i : {6, 7, 8, 9}) s.text(q.value(i));
  }
  finished(c, q);
}

void addChunks(sql::Connection& c, DigestStream& s, ContentDigest& d) {
  QSqlQuery q = select(
      c,
      QStringLiteral("SELECT id, stream_id, seq, sample_count, payload FROM chunks ORDER BY id"));
  while (q.next()) {
    s.text(QStringLiteral("chunk"));
    for (int i : {0, 1, 2, 3}) s.integer(q.value(i).toLongLong());
    s.bytes(q.value(4).toByteArray());
    ++d.chunks;
    d.samples += q.value(3).toLongLong();
  }
  finished(c, q);
}

void addAnalyses(sql::Connection& c, DigestStream& s, ContentDigest& d, qint64 through) {
  QSqlQuery q = select(
      c,
      QStringLiteral("SELECT id, run_id, kind, revision, coalesce(parent_id, 0), created_utc,"
                     " actor, reason, reference_stream, device_stream, parameters_json,"
                     " result_json, software_version, git_hash FROM analyses"
                     " WHERE id <= ? ORDER BY id"),
      {through});
  while (q.next()) {
    s.text(QStringLiteral("analysis"));
    for (int i : {0, 1}) s.integer(q.value(i).toLongLong());
    s.text(q.value(2));
    for (int i : {3, 4}) s.integer(q.value(i).toLongLong());
    for (int i = 5; i <= 13; ++i) s.text(q.value(i));
    ++d.analyses;
    d.analysesThrough = q.value(0).toLongLong();
  }
  finished(c, q);
}

}  // namespace

QJsonObject ContentDigest::toJson() const {
  return {{"chunks", chunks},
          {"samples", samples},
          {"analyses", analyses},
          {"analyses_through", analysesThrough},
          {"content_sha256", sha256}};
}

ContentDigest ContentDigest::fromJson(const QJsonObject& o) {
  ContentDigest d;
  d.chunks = o.value("chunks").toInteger();
  d.samples = o.value("samples").toInteger();
  d.analyses = o.value("analyses").toInteger();
  d.analysesThrough = o.value("analyses_through").toInteger();
  d.sha256 = o.value("content_sha256").toString();
  return d;
}

ContentDigest computeContentDigest(sql::Connection& c, std::optional<qint64> throughAnalysis) {
  ContentDigest d;
  DigestStream s;
  s.text(QString::fromLatin1(kContentDigestVersion));
  addMetadata(c, s);
  addStreams(c, s);
  addRuns(c, s);
  addChunks(c, s, d);
  addAnalyses(c, s, d, throughAnalysis.value_or(std::numeric_limits<qint64>::max()));
  // A cut-off above the newest analysis covers the same evidence: name the one really covered.
  if (throughAnalysis && d.analysesThrough < *throughAnalysis) d.analysesThrough = *throughAnalysis;
  d.sha256 = s.hex();
  return d;
}

QString legacyCloseDigest(sql::Connection& c) {
  QCryptographicHash hash(QCryptographicHash::Sha256);
  QSqlQuery q = select(
      c, QStringLiteral("SELECT id, stream_id, seq, sample_count, crc32 FROM chunks ORDER BY id"));
  while (q.next())
    hash.addData(QStringLiteral("chunk %1 %2 %3 %4 %5\n")
                     .arg(q.value(0).toLongLong())
                     .arg(q.value(1).toLongLong())
                     .arg(q.value(2).toLongLong())
                     .arg(q.value(3).toLongLong())
                     .arg(q.value(4).toLongLong())
                     .toUtf8());
  QSqlQuery a = select(c, QStringLiteral("SELECT id, result_sha256 FROM analyses ORDER BY id"));
  while (a.next())
    hash.addData(QStringLiteral("analysis %1 %2\n")
                     .arg(a.value(0).toLongLong())
                     .arg(a.value(1).toString())
                     .toUtf8());
  return QString::fromLatin1(hash.result().toHex());
}

}  // namespace rb::session
