#include "session/session_reader.h"

#include "session/chunk_scan.h"
#include "session/integrity.h"
#include "session/metadata_store.h"
#include "session/reader_state.h"
#include "session/schema.h"

#include <QSqlQuery>
#include <limits>

namespace rb::session {
namespace {

void readSchema(SessionReader::Impl& d) {
  QMap<QString, QString> keys;
  try {
    keys = loadMetadataKeys(d.db());
  } catch (const SessionError& e) {
    throw SessionError(d.path.toStdString() + ": damaged beyond reading its schema (" + e.what() +
                       ")");
  }
  d.schemaVersion = keys.value(schema::kSchemaVersionKey).toInt();
  if (d.schemaVersion <= 0)
    throw SessionError(d.path.toStdString() + ": not a RollBench session (no schema version)");
  if (d.schemaVersion > kSchemaVersion)
    throw SessionError(d.path.toStdString() + ": made by a newer RollBench (schema " +
                       std::to_string(d.schemaVersion) + ", this build reads up to " +
                       std::to_string(kSchemaVersion) + ")");
  d.state = keys.value(schema::kStateKey);
  d.utf8Text =
      sql::scalar(d.db(), QStringLiteral("PRAGMA encoding")).toString() == QLatin1String("UTF-8");
}

// Room for the samples of the chunks that overlap the window (an upper bound): a 900 k-sample
// stream grown by doubling held ~1.6x its size at its last reallocation. Advice only: a count
// that cannot be read or allocated (a damaged chunk table) leaves the series to grow.
void reserveFor(sql::Connection& c, qint64 streamId, const TimeWindow& window,
                dsp::TimedSeries& out) {
  QSqlQuery count(c.db());
  count.prepare(
      QStringLiteral("SELECT coalesce(sum(sample_count), 0) FROM chunks"
                     " WHERE stream_id = ? AND last_s >= ? AND first_s <= ?"));
  count.addBindValue(streamId);
  count.addBindValue(std::max(window.start_s, -std::numeric_limits<double>::max()));
  count.addBindValue(std::min(window.end_s, std::numeric_limits<double>::max()));
  if (!count.exec() || !count.next()) return;
  try {
    const auto bound = static_cast<std::size_t>(std::max<qint64>(0, count.value(0).toLongLong()));
    out.time_s.reserve(bound);
    out.value.reserve(bound);
  } catch (const std::exception&) {  // std::length_error, std::bad_alloc
    out = {};
  }
}

}  // namespace

SessionReader::SessionReader(const QString& path) : d_(std::make_unique<Impl>()) {
  d_->path = path;
  checkFileLevel(path, d_->openReport);
  d_->connection = std::make_unique<sql::Connection>(path, true);
  // A truncated file is shorter than its header says; SQLite refuses to read it at all unless
  // writable_schema is on, and then reads the pages that are there. The connection is read-only,
  // so nothing can be written through it either way.
  sql::run(d_->db(), QStringLiteral("PRAGMA writable_schema = ON"));
  checkApplicationId(d_->db());
  readSchema(*d_);
  checkSealState(d_->state, d_->openReport);
  checkSqlite(d_->db(), false, d_->openReport);
  d_->openReport.opened = true;
}

SessionReader::~SessionReader() = default;

const QString& SessionReader::path() const {
  return d_->path;
}
int SessionReader::schemaVersion() const {
  return d_->schemaVersion;
}
bool SessionReader::closedCleanly() const {
  return d_->state == QLatin1String("closed") && d_->openReport.ok();
}
const IntegrityReport& SessionReader::openReport() const {
  return d_->openReport;
}
bool SessionReader::live() const {
  return d_->openReport.live;
}

IntegrityReport SessionReader::verify() const {
  IntegrityReport report;
  checkFileLevel(d_->path, report);
  checkSealState(d_->state, report);
  checkSqlite(d_->db(), true, report);
  checkContent(d_->db(), report);
  report.opened = true;
  return report;
}

SessionMetadata SessionReader::metadata() const {
  return metadataFromKeys(loadMetadataKeys(d_->db()));
}

dsp::TimedSeries SessionReader::readStream(qint64 streamId, const TimeWindow& window,
                                           ChunkReadStats* stats) const {
  ChunkReadStats local;
  ChunkReadStats& st = stats ? *stats : local;
  dsp::TimedSeries out;
  reserveFor(d_->db(), streamId, window, out);
  double last = -INFINITY;
  qint64 nextSeq = 0;
  QStringList problems;
  DecodedChunk decoded;
  scanChunks(
      d_->db(), streamId,
      [&](const StoredChunk& chunk) {
        QString why;
        if (validateChunk(chunk, decoded, &why) && !(decoded.time_s.front() > last))
          why = QStringLiteral("overlaps the chunk before it in time");
        if (!why.isEmpty()) {
          ++st.chunksSkipped;
          st.problems.push_back(QStringLiteral("chunk %1 (seq %2) skipped: %3")
                                    .arg(chunk.id)
                                    .arg(chunk.seq)
                                    .arg(why));
          return;
        }
        if (chunk.seq != nextSeq)
          st.problems.push_back(QStringLiteral("chunks %1..%2 missing before chunk %3")
                                    .arg(nextSeq)
                                    .arg(chunk.seq - 1)
                                    .arg(chunk.id));
        nextSeq = chunk.seq + 1;
        ++st.chunksRead;
        last = decoded.time_s.back();
        if (chunk.last_s < window.start_s || chunk.first_s > window.end_s) return;
        for (std::size_t i = 0; i < decoded.time_s.size(); ++i) {
          if (decoded.time_s[i] < window.start_s || decoded.time_s[i] > window.end_s) continue;
          out.time_s.push_back(decoded.time_s[i]);
          out.value.push_back(decoded.value[i]);
        }
      },
      problems);
  for (const auto& p : problems) st.problems.push_back(p);
  return out;
}

}  // namespace rb::session
