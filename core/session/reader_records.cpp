// SessionReader: the records besides the samples (streams, runs, analyses, audit, protocols).
#include <QJsonDocument>
#include <QSqlError>
#include <algorithm>

#include "session/audit_chain.h"
#include "session/reader_state.h"

namespace rb::session {
namespace {

// A JSON column read as its stored UTF-8 bytes (analysisColumns()) is parsed as it is.
QJsonObject parseObject(const QVariant& v) {
  if (v.metaType() == QMetaType::fromType<QByteArray>())
    return QJsonDocument::fromJson(v.toByteArray()).object();
  return QJsonDocument::fromJson(v.toString().toUtf8()).object();
}

double realOrNan(const QVariant& v) {
  return v.isNull() ? NAN : v.toDouble();
}

StreamInfo rowToStream(const QSqlQuery& q, bool withCounts) {
  StreamInfo s;
  s.id = q.value(0).toLongLong();
  s.spec = StreamSpec(q.value(1).toString(),
                      parseRole(q.value(2).toString()).value_or(StreamRole::Other),
                      q.value(3).toString(), q.value(4).toString(), q.value(5).toDouble());
  if (withCounts) {
    s.chunks = q.value(6).toLongLong();
    s.samples = q.value(7).toLongLong();
    s.first_s = realOrNan(q.value(8));
    s.last_s = realOrNan(q.value(9));
  }
  return s;
}

AnalysisRecord rowToAnalysis(const QSqlQuery& q) {
  AnalysisRecord a;
  a.id = q.value(0).toLongLong();
  a.runId = q.value(1).toLongLong();
  a.kind = q.value(2).toString();
  a.revision = q.value(3).toInt();
  if (!q.value(4).isNull()) a.parentId = q.value(4).toLongLong();
  a.createdUtc = q.value(5).toString();
  a.actor = q.value(6).toString();
  a.reason = q.value(7).toString();
  a.referenceStream = q.value(8).toString();
  a.deviceStream = q.value(9).toString();
  a.parameters = parseObject(q.value(10));
  a.result = parseObject(q.value(11));
  a.softwareVersion = q.value(12).toString();
  a.gitHash = q.value(13).toString();
  return a;
}

// A 1 kHz result is megabytes of JSON: in a UTF-8 file it is read as BLOB, its bytes as stored,
// rather than converted to UTF-16 by SQLite and back to UTF-8 for the parser.
// Without the result, its column reads as NULL (an empty object).
QString analysisColumns(bool utf8, SessionReader::Part part = SessionReader::Part::Whole) {
  const bool whole = part == SessionReader::Part::Whole;
  return QStringLiteral(
             "SELECT id, run_id, kind, revision, parent_id, created_utc, actor, reason,"
             " reference_stream, device_stream, %1, %2, software_version, git_hash FROM analyses")
      .arg(utf8 ? "CAST(parameters_json AS BLOB)" : "parameters_json",
           !whole ? "NULL"
           : utf8 ? "CAST(result_json AS BLOB)"
                  : "result_json");
}

}  // namespace

std::vector<StreamInfo> SessionReader::streams() const {
  std::vector<StreamInfo> out;
  QSqlQuery q(d_->db().db());
  const bool counted = q.exec(QStringLiteral(
      "SELECT s.id, s.name, s.role, s.unit, s.source, s.nominal_rate_hz, count(c.id),"
      " coalesce(sum(c.sample_count), 0), min(c.first_s), max(c.last_s)"
      " FROM streams s LEFT JOIN chunks c ON c.stream_id = s.id GROUP BY s.id ORDER BY s.id"));
  if (!counted) {  // chunks unreadable: the streams table alone
    q = sql::run(d_->db(), QStringLiteral("SELECT id, name, role, unit, source, nominal_rate_hz"
                                          " FROM streams ORDER BY id"));
  }
  while (q.next()) out.push_back(rowToStream(q, counted));
  return out;
}

std::optional<StreamInfo> SessionReader::stream(const QString& name) const {
  for (auto& s : streams())
    if (s.spec.name == name) return s;
  return std::nullopt;
}

std::optional<StreamInfo> SessionReader::streamByRole(StreamRole role) const {
  for (auto& s : streams())
    if (s.spec.role == role) return s;
  return std::nullopt;
}

std::vector<RunInfo> SessionReader::runs() const {
  std::vector<RunInfo> out;
  QSqlQuery q = sql::run(
      d_->db(),
      QStringLiteral(
          "SELECT id, kind, name, program_json, start_s, end_s, started_utc, ended_utc, status,"
          " status_detail FROM runs ORDER BY id"));
  while (q.next()) {
    RunInfo r;
    r.id = q.value(0).toLongLong();
    r.kind = parseKind(q.value(1).toString()).value_or(RunKind::Other);
    r.name = q.value(2).toString();
    r.program = parseObject(q.value(3));
    r.start_s = q.value(4).toDouble();
    r.end_s = realOrNan(q.value(5));
    r.startedUtc = q.value(6).toString();
    r.endedUtc = q.value(7).toString();
    r.status = parseStatus(q.value(8).toString()).value_or(RunStatus::Failed);
    r.statusDetail = q.value(9).toString();
    out.push_back(r);
  }
  const bool anyRunning = std::any_of(
      out.begin(), out.end(), [](const RunInfo& r) { return r.status == RunStatus::Running; });
  // The writer never ended them: the recording was interrupted, unless it is still going on.
  if (anyRunning && !d_->openReport.live) {
    QSqlQuery last(d_->db().db());
    const double lastSample =
        last.exec(QStringLiteral("SELECT max(last_s) FROM chunks")) && last.next()
            ? realOrNan(last.value(0))
            : NAN;
    for (auto& r : out)
      if (r.status == RunStatus::Running) {
        r.status = RunStatus::Interrupted;
        r.end_s = std::isfinite(lastSample) ? std::max(lastSample, r.start_s) : r.start_s;
        r.statusDetail = QStringLiteral("recording interrupted: the session was not closed");
      }
  }
  return out;
}

std::optional<RunInfo> SessionReader::run(qint64 id) const {
  for (auto& r : runs())
    if (r.id == id) return r;
  return std::nullopt;
}

std::optional<RunInfo> SessionReader::lastRun(RunKind kind) const {
  std::optional<RunInfo> best;
  for (auto& r : runs())
    if (r.kind == kind && (!best || r.start_s >= best->start_s)) best = r;
  return best;
}

std::vector<AnalysisRecord> SessionReader::analyses(Part part) const {
  std::vector<AnalysisRecord> out;
  QSqlQuery q =
      sql::run(d_->db(), analysisColumns(d_->utf8Text, part) + QStringLiteral(" ORDER BY id"));
  while (q.next()) out.push_back(rowToAnalysis(q));
  return out;
}

std::optional<AnalysisRecord> SessionReader::latestAnalysis(qint64 runId, const QString& kind,
                                                            Part part) const {
  QSqlQuery q =
      sql::run(d_->db(),
               analysisColumns(d_->utf8Text, part) +
                   QStringLiteral(" WHERE run_id = ? AND kind = ? ORDER BY revision DESC LIMIT 1"),
               {runId, kind});
  if (!q.next()) return std::nullopt;
  return rowToAnalysis(q);
}

std::optional<AnalysisRecord> SessionReader::latestAnalysisOfKind(const QString& kind) const {
  QSqlQuery q =
      sql::run(d_->db(),
               analysisColumns(d_->utf8Text) +
                   QStringLiteral(" WHERE kind = ? ORDER BY run_id DESC, revision DESC LIMIT 1"),
               {kind});
  if (!q.next()) return std::nullopt;
  return rowToAnalysis(q);
}

std::optional<AnalysisRecord> SessionReader::analysis(qint64 id, Part part) const {
  QSqlQuery q = sql::run(
      d_->db(), analysisColumns(d_->utf8Text, part) + QStringLiteral(" WHERE id = ?"), {id});
  if (!q.next()) return std::nullopt;
  return rowToAnalysis(q);
}

std::vector<AuditEntry> SessionReader::audit() const {
  return loadAudit(d_->db());
}

std::vector<ProtocolRecord> SessionReader::protocols() const {
  std::vector<ProtocolRecord> out;
  QSqlQuery q = sql::run(
      d_->db(),
      QStringLiteral(
          "SELECT p.protocol_id, p.issued_utc, p.language, p.authorised_by, p.replaces,"
          " p.amendment_reason, p.document_sha256, s.signer, s.self_signed FROM protocols p"
          " LEFT JOIN signatures s ON s.id = (SELECT max(id) FROM signatures WHERE protocol_id = "
          "p.protocol_id)"
          " ORDER BY p.issued_utc, p.protocol_id"));
  while (q.next())
    out.push_back({q.value(0).toString(), q.value(1).toString(), q.value(2).toString(),
                   q.value(3).toString(), q.value(4).toString(), q.value(5).toString(),
                   q.value(6).toString().toLatin1(), !q.value(7).isNull(), q.value(7).toString(),
                   q.value(8).toInt() != 0});
  return out;
}

}  // namespace rb::session
