#pragma once
// The SQL schema of a .rbsession file, version kSchemaVersion (docs/session-format.md).
#include <QStringList>

#include "session/sql_util.h"

namespace rb::session::schema {

// Metadata keys that belong to the file itself (the rest describe the test).
inline constexpr const char* kSchemaVersionKey = "rb.schema_version";
inline constexpr const char* kSessionIdKey = "rb.session_id";
inline constexpr const char* kCreatedKey = "rb.created_utc";
inline constexpr const char* kSoftwareKey = "rb.software_version";
inline constexpr const char* kGitHashKey = "rb.git_hash";
inline constexpr const char* kStateKey = "rb.state";  // "recording", "reviewing", "closed"

inline constexpr int kPageSize = 32768;

// Before anything is written to a new file: the page size.
void configureNewFile(sql::Connection& c);
// Creates every table in an empty database, inside the caller's transaction.
void create(sql::Connection& c);
// The pragmas of a connection that writes: WAL, synchronous NORMAL, foreign keys.
void configureWriter(sql::Connection& c);
QStringList tableNames();

}  // namespace rb::session::schema
