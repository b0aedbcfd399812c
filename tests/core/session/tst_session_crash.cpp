// A child process records and is killed with SIGKILL at random points, 50 times: each time the
// session reopens, verifies with no error, and loses at most 100 ms of the samples the child had
// handed to the writer.
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QtTest>

#include "session/session_reader.h"

using namespace rb::session;

class SessionCrashTest : public QObject {
  Q_OBJECT

 private slots:
  void killNineLosesAtMost100ms();
};

namespace {

double lastAppended(const QByteArray& output) {
  double last = NAN;
  for (const QByteArray& line : output.split('\n'))
    if (line.startsWith("appended ")) last = line.mid(9).toDouble();
  return last;
}

}  // namespace

void SessionCrashTest::killNineLosesAtMost100ms() {
  QTemporaryDir dir;
  QRandomGenerator rng(20240501);  // fixed seed: the same kill points on every run
  constexpr int kKills = 50;
  double worstLoss = 0;
  for (int i = 0; i < kKills; ++i) {
    const QString path = dir.filePath(QStringLiteral("crash-%1.rbsession").arg(i));
    QProcess child;
    child.start(QStringLiteral(SESSION_CRASH_CHILD), {path});
    QVERIFY(child.waitForStarted());
    QByteArray output;
    while (!output.contains("ready\n") && child.waitForReadyRead(10000))
      output += child.readAllStandardOutput();
    QVERIFY2(output.contains("ready\n"), "the child did not start recording");
    const int killAfter_ms = rng.bounded(10, 1500);
    QTest::qWait(killAfter_ms);
    child.kill();  // SIGKILL on Unix
    QVERIFY(child.waitForFinished(10000));
    output += child.readAllStandardOutput();
    const double handed = lastAppended(output);

    const SessionReader reader(path);
    const IntegrityReport report = reader.verify();
    QVERIFY2(report.ok(),
             qPrintable(QStringLiteral("kill %1 after %2 ms: %3")
                            .arg(i)
                            .arg(killAfter_ms)
                            .arg(report.issues.empty() ? QString() : report.issues.front().what)));
    const auto runs = reader.runs();
    QCOMPARE(runs.size(), std::size_t(1));
    QCOMPARE(runs[0].status, RunStatus::Interrupted);
    for (const char* name : {"stand", "sensor"}) {
      const auto series = reader.readStream(reader.stream(name)->id);
      const double recovered = series.size() ? series.time_s.back() : 0.0;
      if (std::isnan(handed)) continue;  // killed before the first append returned
      const double loss = handed - recovered;
      worstLoss = std::max(worstLoss, loss);
      QVERIFY2(
          loss <= 0.100,
          qPrintable(QStringLiteral("kill %1: %2 s lost from '%3'").arg(i).arg(loss).arg(name)));
      // What was recovered is exactly what was recorded: sample k at k / 1000 s.
      for (std::size_t k = 0; k < series.size(); ++k) QCOMPARE(series.time_s[k], (k + 1) / 1000.0);
    }
  }
  qInfo("worst loss over %d kills: %.3f s", kKills, worstLoss);
}

QTEST_GUILESS_MAIN(SessionCrashTest)
#include "tst_session_crash.moc"
