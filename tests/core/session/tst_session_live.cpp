// Live and killed sessions: a session whose writer is still open reads as a snapshot that says
// "recording in progress", is never written by a reader, and is refused for re-analysis and for
// appending; a session whose writer was SIGKILLed is not live, is recovered with the samples it
// holds and its run ending at the last sample, and re-analyses any number of times alike; a
// session file is created exclusively.
#include <QCryptographicHash>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "session/live_lock.h"
#include "session/session_reader.h"
#include "session/session_review.h"
#include "session_fixture.h"

using namespace rb::session;

class SessionLiveTest : public QObject {
  Q_OBJECT

 private slots:
  void liveSessionReadsAsSnapshotAndIsNeverWritten();
  void liveSessionIsRefusedForReanalysisAndAppend();
  void killedSessionIsNotLiveAndReanalysesAlike();
  void sessionFileIsCreatedExclusively();
  void unusedClaimLeavesNoFile();
};

namespace {

// Every byte of the session and its log: what a reader must leave exactly as it found it.
QByteArray fingerprint(const QString& path) {
  QCryptographicHash hash(QCryptographicHash::Sha256);
  for (const QString& name : {path, path + "-wal"}) {
    QFile f(name);
    if (f.open(QIODevice::ReadOnly)) hash.addData(f.readAll());
    hash.addData(name.toUtf8());
  }
  return hash.result().toHex();
}

bool mentions(const IntegrityReport& report, const QString& text) {
  for (const auto& issue : report.issues)
    if (issue.what.contains(text, Qt::CaseInsensitive)) return true;
  return false;
}

struct OpenRecording {
  std::unique_ptr<SessionWriter> writer;
  StreamId reference = 0, device = 0;
  RunId run = 0;
  testing::Recording data;
};

// A writer left open after committing 20 s of both streams, with its run still running.
OpenRecording startRecording(const QString& path) {
  OpenRecording r;
  r.data = testing::makeRecording(40.0, 50.0, 0.02, 7);
  r.writer = SessionWriter::create(path, testing::exampleMetadata());
  r.reference = r.writer->addStream({"stand", StreamRole::Reference, "deg", "test", 50});
  r.device = r.writer->addStream({"sensor", StreamRole::Device, "deg", "test", 50});
  r.run = r.writer->beginRun(RunKind::Dynamic, "dynamic", {}, r.data.reference.time_s.front());
  const std::size_t half = r.data.reference.size() / 2;
  r.writer->append(r.reference, std::span(r.data.reference.time_s).first(half),
                   std::span(r.data.reference.value).first(half));
  r.writer->append(r.device, std::span(r.data.device.time_s).first(half),
                   std::span(r.data.device.value).first(half));
  r.writer->flush();
  return r;
}

struct ChildRecording {
  std::unique_ptr<QProcess> process = std::make_unique<QProcess>();
  QByteArray output;
};

// session_crash_child recording in real time, until it has appended at least `seconds`.
bool startChild(ChildRecording& child, const QString& path, double seconds) {
  child.process->start(QStringLiteral(SESSION_CRASH_CHILD), {path});
  if (!child.process->waitForStarted()) return false;
  const QByteArray want = QByteArray("appended ") + QByteArray::number(seconds, 'f', 3);
  while (!child.output.contains(want) && child.process->waitForReadyRead(10000))
    child.output += child.process->readAllStandardOutput();
  return child.output.contains(want);
}

}  // namespace

void SessionLiveTest::liveSessionReadsAsSnapshotAndIsNeverWritten() {
  QTemporaryDir dir;
  const QString path = dir.filePath("live.rbsession");
  OpenRecording rec = startRecording(path);
  QVERIFY(LiveLock::isHeld(path));
  const QByteArray before = fingerprint(path);
  const std::size_t half = rec.data.reference.size() / 2;
  {
    const SessionReader reader(path);
    QVERIFY(reader.live());
    QVERIFY(!reader.closedCleanly());
    QVERIFY2(mentions(reader.openReport(), "recording in progress"),
             "the open report does not say it");
    QVERIFY(!mentions(reader.openReport(), "interrupted"));
    const IntegrityReport full = reader.verify();
    QVERIFY2(full.ok(), qPrintable(full.issues.empty() ? QString() : full.issues.front().what));
    QVERIFY(full.live);
    QVERIFY(mentions(full, "recording in progress"));
    QVERIFY(!mentions(full, "interrupted") && !mentions(full, "crash"));
    const auto runs = reader.runs();
    QCOMPARE(runs.size(), std::size_t(1));
    QCOMPARE(runs[0].status, RunStatus::Running);  // not "interrupted": it is still running
    QVERIFY(std::isnan(runs[0].end_s));
    const auto ref = reader.readStream(reader.stream("stand")->id);
    QCOMPARE(ref.size(), half);  // the committed snapshot, exactly
    QCOMPARE(ref.time_s.back(), rec.data.reference.time_s[half - 1]);
  }
  QCOMPARE(fingerprint(path), before);  // the reader wrote nothing, not even a checkpoint

  // The recording goes on and closes as if nobody had looked.
  rec.writer->append(rec.reference, std::span(rec.data.reference.time_s).subspan(half),
                     std::span(rec.data.reference.value).subspan(half));
  rec.writer->append(rec.device, std::span(rec.data.device.time_s).subspan(half),
                     std::span(rec.data.device.value).subspan(half));
  rec.writer->endRun(rec.run, RunStatus::Completed, rec.data.reference.time_s.back());
  rec.writer->close();
  QVERIFY2(!rec.writer->failed(), qPrintable(rec.writer->failure()));
  QVERIFY(!LiveLock::isHeld(path));
  const SessionReader reader(path);
  QVERIFY(!reader.live());
  QVERIFY(reader.closedCleanly());
  QVERIFY(reader.verify().ok());
  QCOMPARE(reader.runs()[0].status, RunStatus::Completed);
  QCOMPARE(reader.readStream(reader.stream("sensor")->id).size(), rec.data.device.size());
}

void SessionLiveTest::liveSessionIsRefusedForReanalysisAndAppend() {
  QTemporaryDir dir;
  const QString path = dir.filePath("live.rbsession");
  OpenRecording rec = startRecording(path);
  const QByteArray before = fingerprint(path);
  try {
    reanalyze(path, rec.run, {}, "QA", "while recording");
    QFAIL("reanalyze() accepted a live session");
  } catch (const SessionError& e) {
    QVERIFY2(QString::fromUtf8(e.what()).contains("recording in progress"), e.what());
  }
  try {
    SessionWriter::openForAppend(path);
    QFAIL("openForAppend() accepted a live session");
  } catch (const SessionError& e) {
    QVERIFY2(QString::fromUtf8(e.what()).contains("recording in progress"), e.what());
  }
  QCOMPARE(fingerprint(path), before);
  rec.writer->endRun(rec.run, RunStatus::Completed,
                     rec.data.reference.time_s[rec.data.reference.size() / 2 - 1]);
  rec.writer->close();
  QVERIFY2(!rec.writer->failed(), qPrintable(rec.writer->failure()));
  const SessionReader reader(path);
  QVERIFY(reader.closedCleanly());
  for (const auto& entry : reader.audit()) QVERIFY(entry.action != QLatin1String("session.reopen"));
}

void SessionLiveTest::killedSessionIsNotLiveAndReanalysesAlike() {
  QTemporaryDir dir;
  const QString path = dir.filePath("killed.rbsession");
  ChildRecording child;
  QVERIFY2(startChild(child, path, 3.0), "the child did not record 3 s");
  QVERIFY(LiveLock::isHeld(path));  // held by another process
  {
    const SessionReader reader(path);
    QVERIFY(reader.live());
    QCOMPARE(reader.runs()[0].status, RunStatus::Running);
  }
  child.process->kill();  // SIGKILL: the writer never closes
  QVERIFY(child.process->waitForFinished(10000));
  QVERIFY(!LiveLock::isHeld(path));  // the kernel dropped the lock with the process

  double lastSample = 0.0;
  std::size_t samples = 0;
  {
    const SessionReader reader(path);
    QVERIFY(!reader.live());
    QVERIFY(mentions(reader.openReport(), "interrupted"));
    const auto stand = reader.readStream(reader.stream("stand")->id);
    const auto sensor = reader.readStream(reader.stream("sensor")->id);
    QVERIFY(stand.size() >= 2900);  // >= 2.9 s of the 3 s handed over at 1 kHz
    samples = stand.size();
    lastSample = std::max(stand.time_s.back(), sensor.time_s.back());
  }
  const RunId run = 1;
  const AnalysisRecord first = reanalyze(path, run, {}, "QA", "after the crash");
  const AnalysisRecord second = reanalyze(path, run, {}, "QA", "again");
  QCOMPARE(first.revision, 1);
  QCOMPARE(second.revision, 2);
  QCOMPARE(second.result, first.result);  // the same data in the same window: the same numbers
  QVERIFY(first.result["error_rms_deg"].toDouble() > 0.0);

  const SessionReader reader(path);
  QVERIFY(reader.closedCleanly());
  const IntegrityReport report = reader.verify();
  QVERIFY2(report.ok(), qPrintable(report.issues.empty() ? QString() : report.issues.front().what));
  const auto info = reader.run(run);
  QCOMPARE(info->status, RunStatus::Interrupted);
  QCOMPARE(info->end_s, lastSample);  // the last sample the file holds, never start_s
  QVERIFY(info->end_s > info->start_s);
  QVERIFY2(info->statusDetail.contains("not closed"), qPrintable(info->statusDetail));
  QCOMPARE(reader.readStream(reader.stream("stand")->id).size(), samples);  // nothing dropped
}

void SessionLiveTest::sessionFileIsCreatedExclusively() {
  QTemporaryDir dir;
  const QString path = dir.filePath("once.rbsession");
  LiveLock claim = LiveLock::claimNew(path);
  QVERIFY(claim.held());
  QVERIFY(LiveLock::isHeld(path));
  QVERIFY_THROWS_EXCEPTION(SessionError, LiveLock::claimNew(path));
  QVERIFY_THROWS_EXCEPTION(SessionError, SessionWriter::create(path, testing::exampleMetadata()));
  auto writer = SessionWriter::create(std::move(claim), testing::exampleMetadata());
  QVERIFY(LiveLock::isHeld(path));
  writer->close();
  QVERIFY2(!writer->failed(), qPrintable(writer->failure()));
  QVERIFY(!LiveLock::isHeld(path));
  QVERIFY(SessionReader(path).closedCleanly());
  QVERIFY_THROWS_EXCEPTION(SessionError, SessionWriter::create(path, testing::exampleMetadata()));
}

void SessionLiveTest::unusedClaimLeavesNoFile() {
  QTemporaryDir dir;
  const QString path = dir.filePath("unused.rbsession");
  {
    LiveLock claim = LiveLock::claimNew(path);
    QVERIFY(QFile::exists(path));
    claim.releaseAndRemoveIfEmpty();
  }
  QVERIFY(!QFile::exists(path));
  LiveLock::claimNew(path).releaseAndRemoveIfEmpty();
  QVERIFY(!QFile::exists(path));
}

QTEST_GUILESS_MAIN(SessionLiveTest)
#include "tst_session_live.moc"
