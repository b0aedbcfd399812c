// SessionWriter: runs, analyses, protocols and audit entries (the rare, important records,
// each committed at once).
#include <QJsonDocument>
#include <cmath>

#include "session/audit_chain.h"
#include "session/writer_state.h"
#include "version/version.h"

namespace rb::session {
namespace {

QString compact(const QJsonObject& o) {
  return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact));
}

void requireUsable(const SessionWriter::Impl& d, const char* what) {
  if (d.closed) throw SessionError(std::string(what) + ": the writer is closed");
  if (!d.failure.isEmpty())
    throw SessionError(std::string(what) + ": the writer has failed: " + d.failure.toStdString());
}

}  // namespace

RunId SessionWriter::beginRun(RunKind kind, const QString& name, const QJsonObject& program,
                              double start_s) {
  requireUsable(*d_, "beginRun()");
  if (!std::isfinite(start_s)) throw SessionError("beginRun(): start time is not finite");
  RunId id = 0;
  d_->guarded([&] {
    d_->ensureTransaction();
    QSqlQuery q = sql::run(d_->db(),
                           QStringLiteral("INSERT INTO runs (kind, name, program_json, start_s,"
                                          " started_utc, status, status_detail)"
                                          " VALUES (?, ?, ?, ?, ?, 'running', '')"),
                           {kindName(kind), name, compact(program), start_s, sql::utcNow()});
    id = q.lastInsertId().toLongLong();
    appendAudit(d_->db(), d_->actor, QStringLiteral("run.begin"),
                QStringLiteral("run %1: %2 '%3'").arg(id).arg(kindName(kind), name));
    d_->commit();
  });
  requireUsable(*d_, "beginRun()");
  return id;
}

void SessionWriter::endRun(RunId run, RunStatus status, double end_s, const QString& detail) {
  if (status == RunStatus::Running) throw SessionError("endRun(): a run cannot end as running");
  d_->guarded([&] {
    d_->flushBuffers();
    const QSqlQuery q = sql::run(
        d_->db(),
        QStringLiteral("UPDATE runs SET end_s = ?, ended_utc = ?, status = ?, status_detail = ?"
                       " WHERE id = ? AND status = 'running'"),
        {end_s, sql::utcNow(), statusName(status), detail, run});
    if (q.numRowsAffected() != 1)
      throw SessionError("endRun(): run " + std::to_string(run) + " is not running");
    appendAudit(d_->db(), d_->actor, QStringLiteral("run.end"),
                QStringLiteral("run %1: %2 %3").arg(run).arg(statusName(status), detail).trimmed());
    d_->commit();
  });
}

void SessionWriter::setRunStart(RunId run, double start_s) {
  if (!std::isfinite(start_s)) throw SessionError("setRunStart(): the start must be finite");
  // Misuse (a run no longer running) is refused without failing the writer: the data is fine.
  bool moved = false;
  const bool written = d_->guarded([&] {
    d_->ensureTransaction();
    const QSqlQuery q = sql::run(
        d_->db(), QStringLiteral("UPDATE runs SET start_s = ? WHERE id = ? AND status = 'running'"),
        {start_s, run});
    moved = q.numRowsAffected() == 1;
    if (moved)
      appendAudit(d_->db(), d_->actor, QStringLiteral("run.start"),
                  QStringLiteral("run %1 started at %2 s").arg(run).arg(start_s, 0, 'f', 6));
  });
  if (written && !moved)
    throw SessionError("setRunStart(): run " + std::to_string(run) + " is not running");
}

qint64 SessionWriter::storeAnalysis(const NewAnalysis& a) {
  requireUsable(*d_, "storeAnalysis()");
  qint64 id = 0;
  // A 1 kHz result is ~20 MB of JSON: bound as its UTF-8 bytes and cast to TEXT in SQL (the
  // same stored text), not as a UTF-16 QString that SQLite translates back (over 100 MB more at
  // the peak of a re-analysis). A UTF-16 file (none is made) takes the string.
  const QByteArray resultUtf8 = QJsonDocument(a.result).toJson(QJsonDocument::Compact);
  const QString hash = QString::fromLatin1(sha256Hex(resultUtf8));
  d_->guarded([&] {
    d_->ensureTransaction();
    const int revision =
        sql::scalar(d_->db(),
                    QStringLiteral("SELECT coalesce(max(revision), 0) + 1 FROM analyses"
                                   " WHERE run_id = ? AND kind = ?"),
                    {a.runId, a.kind})
            .toInt();
    const bool utf8 = sql::scalar(d_->db(), QStringLiteral("PRAGMA encoding")).toString() ==
                      QLatin1String("UTF-8");
    QSqlQuery q =
        sql::run(d_->db(),
                 QStringLiteral(
                     "INSERT INTO analyses (run_id, kind, revision, parent_id, created_utc, actor,"
                     " reason, reference_stream, device_stream, parameters_json, result_json,"
                     " result_sha256, software_version, git_hash)"
                     " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, %1, ?, ?, ?)")
                     .arg(utf8 ? "CAST(? AS TEXT)" : "?"),
                 {a.runId, a.kind, revision,
                  a.parentId ? QVariant(*a.parentId) : QVariant(QMetaType::fromType<qint64>()),
                  sql::utcNow(), d_->actor, a.reason, a.referenceStream, a.deviceStream,
                  compact(a.parameters),
                  utf8 ? QVariant(resultUtf8) : QVariant(QString::fromUtf8(resultUtf8)), hash,
                  QString::fromLatin1(rb::kVersion), QString::fromLatin1(rb::kGitHash)});
    id = q.lastInsertId().toLongLong();
    appendAudit(d_->db(), d_->actor, QStringLiteral("analysis.store"),
                compact({{"id", id},
                         {"run", a.runId},
                         {"kind", a.kind},
                         {"revision", revision},
                         {"reason", a.reason},
                         {"result_sha256", hash}}));
    d_->commit();
  });
  requireUsable(*d_, "storeAnalysis()");
  return id;
}

void SessionWriter::recordProtocol(const ProtocolRecord& p) {
  requireUsable(*d_, "recordProtocol()");
  const QString sha = QString::fromLatin1(p.documentSha256);
  d_->guarded([&] {
    d_->ensureTransaction();
    sql::run(d_->db(),
             QStringLiteral("INSERT OR IGNORE INTO protocols (protocol_id, issued_utc, language,"
                            " authorised_by, replaces, amendment_reason, document_sha256)"
                            " VALUES (?, ?, ?, ?, ?, ?, ?)"),
             {p.protocolId, p.issuedUtc, p.language, p.authorisedBy, p.replaces, p.amendmentReason,
              sha});
    sql::run(d_->db(),
             QStringLiteral("UPDATE protocols SET document_sha256 = ? WHERE protocol_id = ?"),
             {sha, p.protocolId});
    QString detail = QStringLiteral("%1 sha256 %2").arg(p.protocolId, sha);
    if (!p.replaces.isEmpty())
      detail += QStringLiteral(" replaces %1: %2").arg(p.replaces, p.amendmentReason);
    appendAudit(d_->db(), d_->actor, QStringLiteral("protocol.issue"), detail);
    if (p.isSigned) {
      sql::run(d_->db(),
               QStringLiteral("INSERT INTO signatures (protocol_id, time_utc, signer, self_signed,"
                              " document_sha256) VALUES (?, ?, ?, ?, ?)"),
               {p.protocolId, sql::utcNow(), p.signer, p.selfSignedCertificate ? 1 : 0, sha});
      appendAudit(d_->db(), d_->actor, QStringLiteral("protocol.sign"),
                  QStringLiteral("%1 by %2%3")
                      .arg(p.protocolId, p.signer,
                           p.selfSignedCertificate ? " (self-signed test certificate)" : ""));
    }
    d_->commit();
  });
  requireUsable(*d_, "recordProtocol()");
}

void SessionWriter::audit(const QString& action, const QString& detail) {
  requireUsable(*d_, "audit()");
  d_->guarded([&] {
    d_->ensureTransaction();
    appendAudit(d_->db(), d_->actor, action, detail);
    d_->commit();
  });
}

}  // namespace rb::session
