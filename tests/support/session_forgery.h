#pragma once
// A forgery of a closed session by someone who knows the published format
// (docs/session-format.md) but holds no key: one sample value changed, then its chunk CRC, the
// close digest, the audit chain and the whole-file seal recomputed, so that every keyless check
// holds again. Only a signature of the content digest can reveal it.
#include <QJsonDocument>
#include <QtEndian>

#include "session/audit_chain.h"
#include "session/chunk_codec.h"
#include "session/content_digest.h"
#include "session/file_seal.h"
#include "session/sql_util.h"

namespace rb::session::testing {

// Adds `delta` to the first value of the middle chunk. With rewriteSignedDigest, the digest in
// every "session.sign" entry is replaced too (the CMS signature cannot be). Throws SessionError.
inline void forgeSample(const QString& path, double delta, bool rewriteSignedDigest = false) {
  {
    sql::Connection c(path, false);
    QSqlQuery q =
        sql::run(c, QStringLiteral("SELECT id, stream_id, seq, sample_count, payload FROM chunks"
                                   " WHERE id = (SELECT (min(id) + max(id)) / 2 FROM chunks)"));
    if (!q.next()) throw SessionError(path.toStdString() + ": no chunk to forge");
    const qint64 id = q.value(0).toLongLong(), count = q.value(3).toLongLong();
    QByteArray payload = q.value(4).toByteArray();
    char* first = payload.data() + 8 * count;  // the values follow the `count` host times
    qToLittleEndian(qFromLittleEndian<double>(first) + delta, first);
    const auto crc = chunkCrc(q.value(1).toLongLong(), q.value(2).toLongLong(), count, payload);
    q.finish();
    sql::run(c, QStringLiteral("UPDATE chunks SET payload = ?, crc32 = ? WHERE id = ?"),
             {payload, static_cast<qint64>(crc), id});
    std::vector<AuditEntry> audit = loadAudit(c);
    QByteArray prev = genesisHash();
    for (auto& e : audit) {
      QJsonObject detail = QJsonDocument::fromJson(e.detail.toUtf8()).object();
      const bool close = e.action == QLatin1String("session.close");
      if (close || (rewriteSignedDigest && e.action == QLatin1String("session.sign"))) {
        const auto through = detail.value("analyses_through").toInteger();
        detail["content_sha256"] = computeContentDigest(c, through).sha256;
        e.detail = QString::fromUtf8(QJsonDocument(detail).toJson(QJsonDocument::Compact));
      }
      e.prevHash = prev;
      e.hash = auditHash(e);
      prev = e.hash;
      sql::run(c,
               QStringLiteral("UPDATE audit SET detail = ?, prev_hash = ?, hash = ? WHERE id = ?"),
               {e.detail, QString::fromLatin1(e.prevHash), QString::fromLatin1(e.hash), e.id});
    }
    c.close();
  }
  QString error;
  if (!writeSeal(path, &error)) throw SessionError(error.toStdString());
}

}  // namespace rb::session::testing
