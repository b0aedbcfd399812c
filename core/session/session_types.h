#pragma once
// The records of a .rbsession file (docs/session-format.md), as plain values. Times named *_s are
// seconds on the host's monotonic clock (the clock every sample is stamped with); *Utc fields are
// ISO-8601 UTC wall-clock strings ("2024-05-01T10:15:00.123Z").
#include <QByteArray>
#include <QJsonObject>
#include <QMap>
#include <QString>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "dsp/error.h"
#include "dsp/series.h"

namespace rb::session {

inline constexpr int kSchemaVersion =
    2;  // 2: the content digest of the evidence (content_digest.h)
inline constexpr const char* kFileSuffix = ".rbsession";

// Misuse of the API or a file that cannot be used; the message names the file and the reason.
class SessionError : public rb::Error {
 public:
  using rb::Error::Error;
};

// The item tested (ISO/IEC 17025 7.8.2.1 e, i, j).
struct DeviceUnderTest {
  QString type;  // "electronic inclinometer", "MEMS gyro vertical", ...
  QString model, serial, firmware, manufacturer;
  QString description;                       // free text for the protocol
  QString condition;                         // condition on receipt: "no visible damage"
  QString receivedDate;                      // ISO-8601 date the item was received
  std::optional<double> tolerance_deg;       // specified limit of the dynamic-error RMS, deg
  std::optional<dsp::Band> workingBand;      // specified working band, Hz
  std::optional<double> linearityTolerance;  // allowed |K - 1|
};

struct Party {
  QString name, address, contact;
};

struct Stand {
  QString model, serial;
  QString calibrationCertificate, calibrationDate, calibrationDue, calibratedBy;
  double encoderUncertainty_deg = 0.0;  // stated standard uncertainty of the reference angle
};

struct Environment {
  std::optional<double> temperature_c, humidity_pct, pressure_hpa;
  QString notes;
};

struct SessionMetadata {
  // Set by the writer when the session is created; ignored when given to SessionWriter::create.
  QString sessionId;  // UUID
  QString createdUtc;
  QString softwareVersion, gitHash;

  DeviceUnderTest device;
  QString operatorName;
  Party customer;
  Party lab;
  QString testSite;  // where the work was done, if not at the lab's address
  Stand stand;
  Environment environment;
  QString profile;  // name of the test profile
  // The sensor's height above the roll axis, m (negative below it): on the stand, as mounted for
  // this test, and on the ship, from the operating condition; absent = not given. Both together
  // move the stand's H to the ship's mounting (program::moveLeverArm).
  std::optional<double> standLeverArm_m, shipLeverArm_m;
  QJsonObject profileJson;       // its parameters
  QMap<QString, QString> extra;  // further keys, stored as "x.<key>"
};

enum class StreamRole { Reference, Device, Command, Field, Other };
QString roleName(StreamRole role);  // "reference", "device", "command", "field", "other"
std::optional<StreamRole> parseRole(const QString& name);

// The streams of an inclinometer's HRM reports (IEC 61162-1), beside its angle stream: heel
// (deg), roll period (s), roll amplitude to port and to starboard (deg); role "other".
inline constexpr const char* kHrmStreams[4] = {"hrm_heel", "hrm_roll_period", "hrm_roll_amp_port",
                                               "hrm_roll_amp_stbd"};

struct StreamSpec {
  StreamSpec() = default;
  StreamSpec(QString name_, StreamRole role_, QString unit_ = QStringLiteral("deg"),
             QString source_ = {}, double nominalRate_hz_ = 0.0)
      : name(std::move(name_)),
        role(role_),
        unit(std::move(unit_)),
        source(std::move(source_)),
        nominalRate_hz(nominalRate_hz_) {}

  QString name;  // unique within the session: "stand", "sensor"
  StreamRole role = StreamRole::Other;
  QString unit = QStringLiteral("deg");
  QString source;               // driver and port, file, ...
  double nominalRate_hz = 0.0;  // 0: unknown
};

struct StreamInfo {
  qint64 id = 0;
  StreamSpec spec;
  qint64 chunks = 0, samples = 0;  // as stored (valid or not)
  double first_s = NAN, last_s = NAN;
};

// Rest: the sensor recorded with the stand held still at 0 deg (its noise at rest, issue 15).
enum class RunKind { Linearity, Dynamic, Trial, Other, Rest };
enum class RunStatus { Running, Completed, Interrupted, Failed };
QString kindName(RunKind kind);  // "linearity", "dynamic", "trial", "other", "rest"
std::optional<RunKind> parseKind(const QString& name);
QString statusName(RunStatus status);  // "running", "completed", "interrupted", "failed"
std::optional<RunStatus> parseStatus(const QString& name);

struct RunInfo {
  qint64 id = 0;
  RunKind kind = RunKind::Dynamic;
  QString name;
  QJsonObject program;                // the stand program (docs/program-format.md), or {}
  double start_s = NAN, end_s = NAN;  // host clock; end NaN while running
  QString startedUtc, endedUtc;
  RunStatus status = RunStatus::Running;  // a "running" run in a closed file reads as interrupted
  QString statusDetail;
};

// One revision of one analysis of one run. kind "dynamic": result = rb::json::analysisToJson;
// kind "linearity": result = the linearity table JSON (docs/session-format.md).
struct AnalysisRecord {
  qint64 id = 0;
  qint64 runId = 0;
  QString kind;
  int revision = 1;
  std::optional<qint64> parentId;  // the revision this one re-analyses
  QString createdUtc, actor, reason;
  QString referenceStream, deviceStream;  // stream names used
  QJsonObject parameters, result;
  QString softwareVersion, gitHash;
};

// What a writer is given to store; revision, time and software are filled in.
struct NewAnalysis {
  qint64 runId = 0;
  QString kind = QStringLiteral("dynamic");
  std::optional<qint64> parentId;
  QString reason;
  QString referenceStream, deviceStream;
  QJsonObject parameters, result;
};

struct AuditEntry {
  qint64 id = 0;
  QString timeUtc, actor, action, detail;
  QByteArray prevHash,
      hash;  // hex SHA-256; hash = SHA-256(prev | id | time | actor | action | detail)
};

// A protocol issued from the session (and, once signed, its signature).
struct ProtocolRecord {
  QString protocolId;
  QString issuedUtc, language, authorisedBy;
  QString replaces, amendmentReason;  // empty unless an amendment
  QByteArray documentSha256;          // hex, of the PDF as written
  bool isSigned = false;
  QString signer;  // certificate subject
  bool selfSignedCertificate = false;
};

struct IntegrityIssue {
  enum class Severity { Info, Warning, Error };
  Severity severity = Severity::Error;
  QString where;  // "file", "sqlite", "chunk 17 of stream 'sensor'", "audit entry 4", ...
  QString what;
};

struct IntegrityReport {
  QString path;
  bool opened = false;  // SQLite could open it and read its schema
  bool live = false;    // a writer holds it open (LiveLock): a recording or review in progress
  bool sealed = false;  // closed cleanly and carries a whole-file CRC
  bool sealMatches = false;
  bool sqliteOk = false;  // PRAGMA integrity_check said "ok"
  bool auditChainOk = false;
  qint64 chunksTotal = 0, chunksValid = 0;
  std::vector<IntegrityIssue> issues;

  bool ok() const;  // no issue of severity Error
  void add(IntegrityIssue::Severity severity, const QString& where, const QString& what);
};

}  // namespace rb::session
