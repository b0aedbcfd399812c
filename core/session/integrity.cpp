#include "session/integrity.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSqlError>
#include <map>

#include "session/audit_chain.h"
#include "session/chunk_scan.h"
#include "session/content_digest.h"
#include "session/file_seal.h"
#include "session/live_lock.h"

namespace rb::session {
namespace {

using Severity = IntegrityIssue::Severity;

void checkPages(const FileHeader& h, IntegrityReport& report) {
  if (h.pageSize < 512 || (h.pageSize & (h.pageSize - 1)) != 0) {
    report.add(Severity::Error, "file",
               QCoreApplication::translate("rb::session::Integrity",
                                           "the header's page size %1 is invalid")
                   .arg(h.pageSize));
    return;
  }
  if (h.size % h.pageSize != 0)
    report.add(Severity::Error, "file",
               QCoreApplication::translate(
                   "rb::session::Integrity",
                   "truncated or extended: %1 bytes is not a whole number of %2-byte pages")
                   .arg(h.size)
                   .arg(h.pageSize));
  else if (h.headerPages > 0 && h.headerPages * h.pageSize > h.size)
    report.add(Severity::Error, "file",
               QCoreApplication::translate(
                   "rb::session::Integrity",
                   "truncated: the header says %1 pages (%2 bytes), the file has %3 bytes")
                   .arg(h.headerPages)
                   .arg(h.headerPages * h.pageSize)
                   .arg(h.size));
}

void checkChunk(const StoredChunk& chunk, std::map<qint64, qint64>& nextSeq,
                IntegrityReport& report) {
  ++report.chunksTotal;
  const QString where =
      QCoreApplication::translate("rb::session::Integrity", "chunk %1 (stream %2, seq %3)")
          .arg(chunk.id)
          .arg(chunk.streamId)
          .arg(chunk.seq);
  DecodedChunk decoded;
  QString why;
  if (!validateChunk(chunk, decoded, &why)) {
    report.add(Severity::Error, where, why);
    return;
  }
  qint64& expected = nextSeq[chunk.streamId];
  if (chunk.seq != expected)
    report.add(Severity::Error, where,
               QCoreApplication::translate("rb::session::Integrity",
                                           "sequence jumps from %1 to %2: chunks are missing")
                   .arg(expected)
                   .arg(chunk.seq));
  expected = chunk.seq + 1;
  ++report.chunksValid;
}

void checkAnalyses(sql::Connection& c, IntegrityReport& report) {
  QSqlQuery q(c.db());
  if (!q.exec(QStringLiteral("SELECT id, result_json, result_sha256 FROM analyses ORDER BY id"))) {
    report.add(Severity::Error, "analyses", q.lastError().text());
    return;
  }
  while (q.next())
    if (sha256Hex(q.value(1).toString().toUtf8()) != q.value(2).toString().toLatin1())
      report.add(Severity::Error,
                 QCoreApplication::translate("rb::session::Integrity", "analysis %1")
                     .arg(q.value(0).toLongLong()),
                 QCoreApplication::translate("rb::session::Integrity",
                                             "the stored result does not match its SHA-256"));
  if (q.lastError().isValid()) report.add(Severity::Error, "analyses", q.lastError().text());
}

// The digest recorded at the last close against the file's content now.
void checkCloseDigest(sql::Connection& c, const std::vector<AuditEntry>& audit,
                      IntegrityReport& report) {
  for (auto it = audit.rbegin(); it != audit.rend(); ++it) {
    if (it->action != QLatin1String("session.close")) continue;
    const auto recorded = QJsonDocument::fromJson(it->detail.toUtf8()).object();
    const bool legacy = !recorded.contains("content_sha256");
    const ContentDigest then = ContentDigest::fromJson(recorded);
    ContentDigest now;
    bool differs = false;
    try {
      now = computeContentDigest(c, legacy ? std::nullopt : std::optional(then.analysesThrough));
      differs = legacy ? recorded.value("sha256").toString() != legacyCloseDigest(c)
                       : then.sha256 != now.sha256;
    } catch (const SessionError& e) {  // chunks unreadable (truncated, damaged pages)
      report.add(Severity::Error, "chunks", QString::fromUtf8(e.what()));
      return;
    }
    if (differs)
      report.add(
          Severity::Error,
          QCoreApplication::translate("rb::session::Integrity", "audit entry %1").arg(it->id),
          QCoreApplication::translate(
              "rb::session::Integrity",
              "the samples, runs, analyses or metadata differ from those recorded when"
              " the session was closed (%1 chunks then, %2 now)")
              .arg(then.chunks)
              .arg(now.chunks));
    return;
  }
  report.add(
      Severity::Error, "audit",
      QCoreApplication::translate("rb::session::Integrity", "closed, but no session.close entry"));
}

}  // namespace

void checkFileLevel(const QString& path, IntegrityReport& report) {
  report.path = path;
  if (!QFileInfo(path).isFile()) throw SessionError(path.toStdString() + ": no such session file");
  report.live = LiveLock::isHeld(path);
  QString error;
  const auto header = readFileHeader(path, &error);
  if (!header && report.live)
    throw SessionError(
        QCoreApplication::translate("rb::session::Integrity",
                                    "%1: recording in progress: nothing committed yet")
            .arg(path)
            .toStdString());
  if (!header) throw SessionError(path.toStdString() + ": " + error.toStdString());
  // With a write-ahead log, the newest pages (the header's page 1 too) may live in the log.
  if (QFileInfo(path + "-wal").size() > 0) {
    if (!report.live)
      report.add(Severity::Warning, "file",
                 QCoreApplication::translate(
                     "rb::session::Integrity",
                     "has a write-ahead log: the file was not closed; its last commits are"
                     " read from the log"));
    return;
  }
  if (header->applicationId != kApplicationId)
    throw SessionError(path.toStdString() + ": not a RollBench session (SQLite application id " +
                       QString::number(header->applicationId, 16).toStdString() + ")");
  checkPages(*header, report);
  report.sealed = header->seal != 0;
  if (!report.sealed) return;
  const auto crc = computeSeal(path);
  report.sealMatches = crc && *crc == header->seal;
  if (!report.sealMatches)
    report.add(Severity::Error, "file",
               QCoreApplication::translate(
                   "rb::session::Integrity",
                   "whole-file CRC-32 is %1 but the seal says %2: the file was changed or"
                   " damaged after it was closed")
                   .arg(crc ? QString::number(*crc, 16)
                            : QCoreApplication::translate("rb::session::Integrity", "unreadable"))
                   .arg(QString::number(header->seal, 16)));
}

void checkApplicationId(sql::Connection& c) {
  if (QFileInfo(c.path() + "-wal").size() == 0) return;  // checked in the file's own header
  QSqlQuery q(c.db());
  if (!q.exec(QStringLiteral("PRAGMA application_id")) || !q.next())
    throw SessionError(c.path().toStdString() + ": damaged: its header cannot be read (" +
                       q.lastError().text().toStdString() + ")");
  const auto id = static_cast<std::uint32_t>(q.value(0).toLongLong());
  if (id != kApplicationId)
    throw SessionError(c.path().toStdString() +
                       ": not a RollBench session (SQLite application id " +
                       QString::number(id, 16).toStdString() + ")");
}

void checkSqlite(sql::Connection& c, bool full, IntegrityReport& report) {
  QSqlQuery q(c.db());
  if (!q.exec(full ? QStringLiteral("PRAGMA integrity_check(20)")
                   : QStringLiteral("PRAGMA quick_check(20)"))) {
    report.add(Severity::Error, "sqlite", q.lastError().text());
    return;
  }
  QStringList lines;
  while (q.next()) lines << q.value(0).toString();
  if (q.lastError().isValid()) lines << q.lastError().text();
  report.sqliteOk = lines == QStringList{QStringLiteral("ok")};
  if (!report.sqliteOk)
    for (const auto& line : lines) report.add(Severity::Error, "sqlite", line);
}

void checkSealState(const QString& state, IntegrityReport& report) {
  if (report.live && state == QLatin1String("recording"))
    report.add(Severity::Warning, "session",
               QCoreApplication::translate("rb::session::Integrity",
                                           "recording in progress: this is a snapshot of what the"
                                           " writer has committed so far"));
  else if (report.live)
    report.add(
        Severity::Warning, "session",
        QCoreApplication::translate("rb::session::Integrity",
                                    "a review is in progress: the session is open for append"));
  else if (state == QLatin1String("recording"))
    report.add(Severity::Warning, "session",
               QCoreApplication::translate(
                   "rb::session::Integrity",
                   "recording was interrupted (kill, crash or power loss): runs left"
                   " running read as interrupted"));
  else if (state == QLatin1String("reviewing"))
    report.add(Severity::Warning, "session",
               QCoreApplication::translate("rb::session::Integrity",
                                           "a review was interrupted before it was closed"));
  else if (state != QLatin1String("closed"))
    report.add(
        Severity::Error, "session",
        QCoreApplication::translate("rb::session::Integrity", "unknown state '%1'").arg(state));
  else if (!report.sealed && QFileInfo(report.path + "-wal").size() == 0)
    report.add(Severity::Error, "file",
               QCoreApplication::translate("rb::session::Integrity",
                                           "closed, but its whole-file seal is missing"));
}

void checkContent(sql::Connection& c, IntegrityReport& report) {
  std::map<qint64, qint64> nextSeq;
  QStringList problems;
  scanChunks(
      c, std::nullopt, [&](const StoredChunk& chunk) { checkChunk(chunk, nextSeq, report); },
      problems);
  for (const auto& p : problems) report.add(Severity::Error, "chunks", p);
  checkAnalyses(c, report);
  std::vector<AuditEntry> audit;
  try {
    audit = loadAudit(c);
  } catch (const SessionError& e) {
    report.add(Severity::Error, "audit", QString::fromUtf8(e.what()));
  }
  report.auditChainOk = checkAuditChain(audit, report);
  const QVariant state =
      sql::scalar(c, QStringLiteral("SELECT value FROM metadata WHERE key = 'rb.state'"));
  if (state.toString() == QLatin1String("closed")) checkCloseDigest(c, audit, report);
}

}  // namespace rb::session
