#pragma once
// A session from two records made elsewhere (e.g. the NBP1406 Seapath pair): one reference and
// one device stream, one completed dynamic run spanning both, analysed (revision 1).
#include <QString>

#include "dsp/series.h"
#include "session/session_review.h"
#include "session/session_types.h"

namespace rb::session {

struct ImportedRecord {
  dsp::TimedSeries series;
  QString name;    // stream name
  QString source;  // file it came from
};

struct ImportOptions {
  DynamicParameters parameters;
  QString runName = QStringLiteral("dynamic (imported)");
  QString actor;  // default: the operator
};

// Creates `path` (must not exist); returns the id of the dynamic run.
qint64 importRecords(const QString& path, const SessionMetadata& metadata,
                     const ImportedRecord& reference, const ImportedRecord& device,
                     const ImportOptions& options = {});

}  // namespace rb::session
