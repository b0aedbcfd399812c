#include "session/schema.h"

#include "session/file_seal.h"
#include "session/session_types.h"

namespace rb::session::schema {
namespace {

const char* const kTables[] = {
    "CREATE TABLE metadata (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "CREATE TABLE streams (id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, role TEXT NOT NULL,"
    " unit TEXT NOT NULL, source TEXT NOT NULL, nominal_rate_hz REAL NOT NULL,"
    " created_utc TEXT NOT NULL)",
    "CREATE TABLE runs (id INTEGER PRIMARY KEY, kind TEXT NOT NULL, name TEXT NOT NULL,"
    " program_json TEXT NOT NULL, start_s REAL NOT NULL, end_s REAL, started_utc TEXT NOT NULL,"
    " ended_utc TEXT, status TEXT NOT NULL, status_detail TEXT NOT NULL)",
    "CREATE TABLE analyses (id INTEGER PRIMARY KEY, run_id INTEGER NOT NULL REFERENCES runs(id),"
    " kind TEXT NOT NULL, revision INTEGER NOT NULL, parent_id INTEGER REFERENCES analyses(id),"
    " created_utc TEXT NOT NULL, actor TEXT NOT NULL, reason TEXT NOT NULL,"
    " reference_stream TEXT NOT NULL, device_stream TEXT NOT NULL, parameters_json TEXT NOT NULL,"
    " result_json TEXT NOT NULL, result_sha256 TEXT NOT NULL, software_version TEXT NOT NULL,"
    " git_hash TEXT NOT NULL, UNIQUE (run_id, kind, revision))",
    "CREATE TABLE audit (id INTEGER PRIMARY KEY, time_utc TEXT NOT NULL, actor TEXT NOT NULL,"
    " action TEXT NOT NULL, detail TEXT NOT NULL, prev_hash TEXT NOT NULL, hash TEXT NOT NULL)",
    "CREATE TABLE protocols (protocol_id TEXT PRIMARY KEY, issued_utc TEXT NOT NULL,"
    " language TEXT NOT NULL, authorised_by TEXT NOT NULL, replaces TEXT NOT NULL,"
    " amendment_reason TEXT NOT NULL, document_sha256 TEXT NOT NULL)",
    "CREATE TABLE signatures (id INTEGER PRIMARY KEY,"
    " protocol_id TEXT NOT NULL REFERENCES protocols(protocol_id), time_utc TEXT NOT NULL,"
    " signer TEXT NOT NULL, self_signed INTEGER NOT NULL, document_sha256 TEXT NOT NULL)",
    // Last, so that VACUUM (on close) lays the samples out after every other table, in order.
    "CREATE TABLE chunks (id INTEGER PRIMARY KEY, stream_id INTEGER NOT NULL REFERENCES "
    "streams(id),"
    " seq INTEGER NOT NULL, sample_count INTEGER NOT NULL, first_s REAL NOT NULL,"
    " last_s REAL NOT NULL, payload BLOB NOT NULL, crc32 INTEGER NOT NULL,"
    " UNIQUE (stream_id, seq))",
};

}  // namespace

void create(sql::Connection& c) {
  for (const char* statement : kTables) sql::run(c, QString::fromLatin1(statement));
  sql::run(c,
           QStringLiteral("PRAGMA application_id = %1").arg(static_cast<qint32>(kApplicationId)));
}

void configureNewFile(sql::Connection& c) {
  // Large pages keep the chunk table two levels deep (root + leaves) up to ~90 MB, so that a
  // file truncated anywhere after the root still reaches every leaf before the cut.
  sql::run(c, QStringLiteral("PRAGMA page_size = %1").arg(kPageSize));
}

void configureWriter(sql::Connection& c) {
  const QString mode = sql::scalar(c, QStringLiteral("PRAGMA journal_mode = WAL")).toString();
  if (mode.compare(QStringLiteral("wal"), Qt::CaseInsensitive) != 0)
    throw SessionError(c.path().toStdString() + ": cannot switch to WAL journal mode (got '" +
                       mode.toStdString() + "')");
  // NORMAL in WAL: a commit survives a process crash (kill -9); only power loss may lose the
  // last commits, never corrupt the file.
  sql::run(c, QStringLiteral("PRAGMA synchronous = NORMAL"));
  sql::run(c, QStringLiteral("PRAGMA foreign_keys = ON"));
  sql::run(c, QStringLiteral("PRAGMA wal_autocheckpoint = 256"));  // pages: a WAL of <= 8 MB
}

QStringList tableNames() {
  return {QStringLiteral("metadata"),  QStringLiteral("streams"),   QStringLiteral("chunks"),
          QStringLiteral("runs"),      QStringLiteral("analyses"),  QStringLiteral("audit"),
          QStringLiteral("protocols"), QStringLiteral("signatures")};
}

}  // namespace rb::session::schema
