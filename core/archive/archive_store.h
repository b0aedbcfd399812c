#pragma once
// What the archive does: push a session file, list, pull it back byte for byte, record QA's
// approval, and the trend of a model's results with control limits. Every function takes an
// open ArchiveConnection and throws ArchiveError when the server refuses or fails; a push
// refused by the lab's policy is a result, not an exception.
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "archive/archive_connection.h"

namespace rb::archive {

struct PushResult {
  enum class Outcome { Stored, AlreadyArchived, Refused };
  Outcome outcome = Outcome::Refused;
  qint64 id = 0;  // the archive's id (stored or already archived)
  QString sessionId, contentSha256, fileSha256;
  qint64 fileBytes = 0;
  QStringList marks;     // accepted despite these (the lab's policy says mark)
  QString reason;        // why refused
  bool sameFile = true;  // already archived: the archived file has the same SHA-256
};
QString outcomeName(PushResult::Outcome o);  // "stored", "already_archived", "refused"

// Reads the file, applies the lab's policy (unsealed, damaged, unsigned: refuse or mark) and
// stores it once per content digest. Throws SessionError when the file is not a readable
// session, ArchiveError when the server fails.
PushResult pushSession(ArchiveConnection& c, const QString& path);
QJsonObject pushResultToJson(const PushResult& r);

struct ListFilter {
  QString serial, model, verdict;  // empty: any
  QString since;                   // ISO date or date-time (UTC); empty: any
  int limit = 0;                   // 0: no limit
};
struct ArchivedSession {
  qint64 id = 0;
  QString sessionId, serial, model, deviceType, createdUtc, testedUtc, verdict, contentSha256;
  QString stand, lab, operatorName, fileName, approval;  // approval: latest decision or empty
  std::optional<double> errorRms_deg, u_deg, tolerance_deg;
  QStringList marks;
};
std::vector<ArchivedSession> listSessions(ArchiveConnection& c, const ListFilter& filter);
QJsonObject sessionToJson(const ArchivedSession& s);  // the keys of list --json

// Writes the archived file to out (which must not exist) and checks its SHA-256 against the one
// recorded at push; returns the SHA-256. Throws ArchiveError (no such id, mismatch, I/O).
QString pullSession(ArchiveConnection& c, qint64 id, const QString& out);

struct Approval {
  qint64 id = 0, sessionPk = 0;
  QString decision, reason, approvedBy, approvedUtc;
};
// QA's decision on an archived session: a new row, the evidence is untouched.
Approval approveSession(ArchiveConnection& c, qint64 id, bool approved, const QString& reason);
std::vector<Approval> approvals(ArchiveConnection& c, qint64 id);

// The trend of a model: sigma and U of its latest archived result per session, in test order,
// and control limits mean +- 3 standard deviations of the lab's accepted results (QA's latest
// decision "approved"); limits need at least two accepted results.
struct ControlLimits {
  int accepted = 0;
  double mean = NAN, sd = NAN, lower = NAN, upper = NAN;
};
struct TrendPoint {
  qint64 id = 0;
  QString sessionId, serial, testedUtc, verdict;
  std::optional<double> errorRms_deg, u_deg;
  bool accepted = false, outsideLimits = false;
};
struct Trend {
  QString model;
  std::vector<TrendPoint> points;
  ControlLimits sigma, u;
};
Trend modelTrend(ArchiveConnection& c, const QString& model);
ControlLimits controlLimits(const std::vector<double>& values);
QJsonObject trendToJson(const Trend& t);

}  // namespace rb::archive
