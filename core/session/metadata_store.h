#pragma once
// SessionMetadata <-> the rows of the metadata table (key, value); keys in
// docs/session-format.md. Absent optional numbers have no row.
#include <QMap>
#include <QString>

#include "session/session_types.h"
#include "session/sql_util.h"

namespace rb::session {

QMap<QString, QString> metadataToKeys(const SessionMetadata& metadata);
SessionMetadata metadataFromKeys(const QMap<QString, QString>& keys);

QMap<QString, QString> loadMetadataKeys(sql::Connection& c);
// Replaces every descriptive key (not "rb.*") with these.
void storeDescriptiveKeys(sql::Connection& c, const QMap<QString, QString>& keys);
void storeKey(sql::Connection& c, const QString& key, const QString& value);

}  // namespace rb::session
