#pragma once
// The hash-chained audit trail: every entry's hash is
//   SHA-256(prev_hash "\n" id "\n" time_utc "\n" actor "\n" action "\n" detail)  (hex),
// and prev_hash is the previous entry's hash (64 zeros for the first). Editing, deleting or
// reordering an entry breaks the chain from there on.
#include <QByteArray>
#include <QString>
#include <vector>

#include "session/session_types.h"
#include "session/sql_util.h"

namespace rb::session {

QByteArray auditHash(const AuditEntry& entry);
QByteArray genesisHash();
QByteArray sha256Hex(const QByteArray& data);

// Appends an entry inside the caller's transaction.
void appendAudit(sql::Connection& c, const QString& actor, const QString& action,
                 const QString& detail);
std::vector<AuditEntry> loadAudit(sql::Connection& c);
// Adds an Error issue for the first broken link; true when the whole chain holds.
bool checkAuditChain(const std::vector<AuditEntry>& entries, IntegrityReport& report);

}  // namespace rb::session
