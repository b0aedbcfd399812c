#pragma once
// Checks of a session file, shared by the reader (on open and in verify()) and the writer
// (the content digest it records when closing).
#include <QJsonObject>

#include "session/session_types.h"
#include "session/sql_util.h"

namespace rb::session {

// SHA-256 over every chunk's (id, stream, seq, count, crc32) and every analysis's result hash,
// in id order: recorded in the "session.close" audit entry, so that replacing a chunk together
// with its CRC, or an analysis together with its hash, is still detected.
struct ContentDigest {
  qint64 chunks = 0, samples = 0, analyses = 0;
  QString sha256;
  QJsonObject toJson() const;
};
ContentDigest contentDigest(sql::Connection& c);

// Before SQLite opens the file: the header; without a write-ahead log (a closed file) also the
// application id, the page count and the seal. Throws SessionError when it is no session at all.
void checkFileLevel(const QString& path, IntegrityReport& report);
// After opening (the WAL included): throws SessionError unless the application id is ours.
void checkApplicationId(sql::Connection& c);
// After opening: PRAGMA quick_check (quick) or integrity_check (full).
void checkSqlite(sql::Connection& c, bool full, IntegrityReport& report);
// The seal field as SQLite sees it (the WAL included) against the file state.
void checkSealState(const QString& state, IntegrityReport& report);
// Every chunk's CRC and sequence, every analysis hash, the audit chain and the close digest.
void checkContent(sql::Connection& c, IntegrityReport& report);

}  // namespace rb::session
