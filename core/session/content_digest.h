#pragma once
// The content digest of a session: SHA-256 over the evidence itself — the metadata the protocol
// prints, the streams, the runs and their programs, every sample chunk's payload bytes, and the
// analyses up to a given id — encoded byte for byte as docs/session-format.md ("Content digest")
// defines, so that a third party can recompute it. Audit entries, protocol records and the file
// state are not evidence and are not covered.
//
// Analyses are append-only (a re-analysis adds a revision, never changes one), so the digest
// "through analysis N" can be recomputed at any later time: a protocol states the N it was
// computed with, and stays checkable after later re-analyses. Closing stores the digest through
// the newest analysis in the "session.close" audit entry.
#include <QJsonObject>
#include <QString>
#include <optional>

#include "session/sql_util.h"

namespace rb::session {

inline constexpr const char* kContentDigestVersion = "RollBench content digest v2";

struct ContentDigest {
  qint64 chunks = 0, samples = 0, analyses = 0;
  qint64 analysesThrough = 0;  // the highest analysis id covered; 0: none
  QString sha256;              // 64 lowercase hex digits
  QJsonObject toJson()
      const;  // {"chunks", "samples", "analyses", "analyses_through", "content_sha256"}
  static ContentDigest fromJson(const QJsonObject& o);
};

// Every analysis with id <= throughAnalysis is covered; nullopt: every analysis in the file.
ContentDigest computeContentDigest(sql::Connection& c,
                                   std::optional<qint64> throughAnalysis = std::nullopt);

// Schema version 1 files recorded a weaker digest in "session.close" {"sha256"}: over every
// chunk's (id, stream, seq, count, crc32) and every analysis's (id, result_sha256). Kept to
// check those files; never written.
QString legacyCloseDigest(sql::Connection& c);

}  // namespace rb::session
