#pragma once
// Checks of a session file, shared by the reader (on open and in verify()) and the writer
// (content_digest.h: the digest it records when closing).
#include "session/session_types.h"
#include "session/sql_util.h"

namespace rb::session {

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
