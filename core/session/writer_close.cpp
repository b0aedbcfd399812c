// SessionWriter::Impl::finish: the end of a session file's writing (session_writer.h, close()).
#include <QJsonDocument>

#include "session/audit_chain.h"
#include "session/content_digest.h"
#include "session/file_seal.h"
#include "session/metadata_store.h"
#include "session/schema.h"
#include "session/writer_state.h"

namespace rb::session {
namespace {

// A run left running ends at the last sample the file holds after its start (as a reader shows
// it), not at the writer's own last sample: a reopened session's writer has none, and a failed
// writer's buffers were never stored.
void interruptRunningRuns(SessionWriter::Impl& d, const QString& reason) {
  sql::run(d.db(),
           QStringLiteral("UPDATE runs SET end_s = max(start_s, coalesce((SELECT max(last_s) FROM"
                          " chunks), start_s)), ended_utc = ?, status = 'interrupted',"
                          " status_detail = ? WHERE status = 'running'"),
           {sql::utcNow(), reason});
}

QString interruptionReason(const SessionWriter::Impl& d) {
  if (!d.failure.isEmpty()) return QStringLiteral("recording stopped: ") + d.failure;
  if (d.recovering) return QStringLiteral("recording interrupted: the session was not closed");
  return QStringLiteral("session closed during the run");
}

// A file size limit is ours, not the disk's: lift it a little so that the final status fits.
void liftSizeLimit(SessionWriter::Impl& d) {
  if (d.options.maxFileBytes <= 0) return;
  const qint64 pages = sql::scalar(d.db(), QStringLiteral("PRAGMA page_count")).toLongLong();
  sql::run(d.db(), QStringLiteral("PRAGMA max_page_count = %1").arg(pages + 64));
}

// Out of WAL mode, then VACUUM: the pages in table order with the samples last and in time
// order, so that a truncated copy keeps every record and a prefix of the samples. VACUUM needs
// free space as large as the file; without it the file stays as it is, still valid.
void leaveWalAndCompact(SessionWriter::Impl& d) {
  sql::run(d.db(), QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
  const QString mode =
      sql::scalar(d.db(), QStringLiteral("PRAGMA journal_mode = DELETE")).toString();
  if (mode.compare(QStringLiteral("delete"), Qt::CaseInsensitive) != 0)
    throw SessionError(d.path.toStdString() +
                       ": cannot leave WAL mode (is the file open elsewhere?); left unsealed");
  QString error;
  sql::tryRun(d.db(), QStringLiteral("VACUUM"), &error);
}

}  // namespace

void SessionWriter::Impl::finish() {
  closed = true;
  if (timer) timer->stop();
  const bool hadFailed = !failure.isEmpty();
  try {
    if (!hadFailed) flushBuffers(), commit();
  } catch (const SessionError& e) {
    fail(QString::fromUtf8(e.what()));
  }
  try {
    if (!failure.isEmpty()) liftSizeLimit(*this);
    ensureTransaction();
    interruptRunningRuns(*this, interruptionReason(*this));
    storeKey(db(), schema::kSchemaVersionKey, QString::number(kSchemaVersion));
    const ContentDigest digest = computeContentDigest(db());
    appendAudit(db(), actor, QStringLiteral("session.close"),
                QString::fromUtf8(QJsonDocument(digest.toJson()).toJson(QJsonDocument::Compact)));
    storeKey(db(), schema::kStateKey, QStringLiteral("closed"));
    commit();
    insertChunk.reset();
    leaveWalAndCompact(*this);
    connection->close();
    QString error;
    if (!writeSeal(path, &error) && failure.isEmpty()) failure = error;
  } catch (const SessionError& e) {
    if (failure.isEmpty()) failure = QString::fromUtf8(e.what());
    if (inTransaction) db().db().rollback();
    inTransaction = false;
  }
  insertChunk.reset();
  connection->close();
  lock.release();
}

}  // namespace rb::session
