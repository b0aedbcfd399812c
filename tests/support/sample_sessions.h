#pragma once
// Sealed sessions for the archive's tests and benchmark, written with the real SessionWriter and
// analysed with the real review code: a two-tone roll and the device with white noise of the
// given sigma (tests/core/session/session_fixture.h), so the archived sigma is a real result.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>

#include "../core/session/session_fixture.h"
#include "session/session_review.h"

namespace rb::test {

struct SampleSession {
  QString serial = QStringLiteral("SN-0042"), model = QStringLiteral("IN-360");
  double noise_deg = 0.1, tolerance_deg = 0.5, duration_s = 120, rate_hz = 50;
  unsigned seed = 1;
  bool signedProtocol = false;
};

// standLeverArm_m, shipLeverArm_m: the metadata's lever arms (absent = not given).
inline QString writeSampleSession(const QString& path, const SampleSession& s,
                                  std::optional<double> standLeverArm_m = {},
                                  std::optional<double> shipLeverArm_m = {}) {
  using namespace rb::session;
  SessionMetadata meta = testing::exampleMetadata();
  meta.device.serial = s.serial;
  meta.device.model = s.model;
  meta.device.tolerance_deg = s.tolerance_deg;
  meta.standLeverArm_m = standLeverArm_m;
  meta.shipLeverArm_m = shipLeverArm_m;
  const auto rec = testing::makeRecording(s.duration_s, s.rate_hz, s.noise_deg, s.seed);
  auto w = SessionWriter::create(path, meta);
  const StreamId ref =
      w->addStream({"stand", StreamRole::Reference, "deg", "sim stand", s.rate_hz});
  const StreamId dev = w->addStream({"sensor", StreamRole::Device, "deg", "sim TSS1", s.rate_hz});
  const RunId run =
      w->beginRun(RunKind::Dynamic, "dynamic", QJsonObject{{"duration_s", s.duration_s}},
                  rec.reference.time_s.front());
  w->append(ref, rec.reference.time_s, rec.reference.value);
  w->append(dev, rec.device.time_s, rec.device.value);
  w->endRun(run, RunStatus::Completed, rec.device.time_s.back());
  if (s.signedProtocol) {
    ProtocolRecord p;
    p.protocolId = QStringLiteral("P-%1").arg(s.seed);
    p.issuedUtc = QStringLiteral("2024-05-03T10:00:00.000Z");
    p.language = QStringLiteral("en");
    p.documentSha256 = QByteArray(64, 'a');
    p.isSigned = true;
    p.signer = QStringLiteral("CN=Motion Test Lab");
    w->recordProtocol(p);
  }
  w->close();
  reanalyze(path, run, {}, QStringLiteral("A. Operator"), QStringLiteral("initial analysis"));
  return path;
}

// Adds a stage-1 table to a closed session, as the linearity page stores it: K = 0.996 at ±5°
// over four periods when the stage passed, K = 0.93 (|K − 1| beyond the 0.01 tolerance) when not.
inline void addLinearityTable(const QString& path, bool pass) {
  using namespace rb::session;
  const qint64 run = SessionReader(path).lastRun(RunKind::Dynamic)->id;
  const double gain = pass ? 0.996 : 0.93;
  QJsonArray points;
  for (double period : {3.0, 5.0, 7.0, 10.0})
    points.append(QJsonObject{{"period_s", period},
                              {"amplitude_deg", 5.0},
                              {"gain", gain},
                              {"phase_deg", -1.0},
                              {"residual_deg", 0.01},
                              {"thd", 0.002},
                              {"pass", pass}});
  auto w = SessionWriter::openForAppend(path);
  w->storeAnalysis({run,
                    "linearity",
                    {},
                    "stage 1",
                    "stand",
                    "sensor",
                    {},
                    QJsonObject{{"tolerance", 0.01},
                                {"gain_mean", gain},
                                {"gain_std", 0.0},
                                {"pass", pass},
                                {"points", points}}});
  w->close();
}

// A session whose recording never closed (state "recording", no seal) but whose last commits
// were checkpointed into the file, so that the file alone holds them (as after a crash and a
// later checkpoint by another SQLite client).
inline QString writeUnsealedSession(const QString& dir, const SampleSession& s) {
  using namespace rb::session;
  const QString live = QDir(dir).filePath("live-" + s.serial + ".rbsession");
  const QString copy = QDir(dir).filePath("unsealed-" + s.serial + ".rbsession");
  const auto rec = testing::makeRecording(20, s.rate_hz, s.noise_deg, s.seed);
  auto w = SessionWriter::create(live, testing::exampleMetadata());
  const StreamId ref =
      w->addStream({"stand", StreamRole::Reference, "deg", "sim stand", s.rate_hz});
  w->beginRun(RunKind::Dynamic, "dynamic", {}, rec.reference.time_s.front());
  w->append(ref, rec.reference.time_s, rec.reference.value);
  w->flush();
  QFile::copy(live, copy);
  QFile::copy(live + "-wal", copy + "-wal");
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "unsealed-copy");
    db.setDatabaseName(copy);
    db.open();
    QSqlQuery(db).exec("PRAGMA wal_checkpoint(TRUNCATE)");
    QSqlQuery(db).exec("PRAGMA journal_mode=DELETE");
    db.close();
  }
  QSqlDatabase::removeDatabase("unsealed-copy");
  QFile::remove(copy + "-shm");
  w->close();
  return copy;
}

}  // namespace rb::test
