// rollbench-cli record against rollbench-devsim, as an operator runs them: Ctrl-C, SIGTERM and
// SIGHUP stop the stand under control and close the session interrupted (exit 130/143/129); a
// sensor sending the wrong sentence type ends the run interrupted with what it sent (exit 1).
#include <signal.h>

#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

namespace {

struct Devsim {
  QProcess process;
  QString stand, sensor;
  explicit Devsim(const QStringList& args) {
    process.start(ROLLBENCH_DEVSIM, args);
    while (process.waitForReadyRead(5000)) {
      while (process.canReadLine()) {
        const auto line = QString::fromUtf8(process.readLine()).trimmed();
        if (line.startsWith("stand: ")) stand = line.mid(7);
        if (line.startsWith("sensor: ")) sensor = line.mid(8);
      }
      if (!stand.isEmpty() && !sensor.isEmpty()) break;
    }
  }
  ~Devsim() {
    process.terminate();
    process.waitForFinished(5000);
  }
};

// A 30 s program within the emulator's default limits (30 deg, 30 deg/s, 60 deg/s^2).
QString writeProgram(const QTemporaryDir& dir) {
  QProcess p;
  const QString path = dir.filePath("program.json");
  p.start(ROLLBENCH_CLI,
          {"synthesize", "--model", "pm", "--hs", "3", "--tp", "9", "--roll-period", "8",
           "--roll-damping", "0.1", "--harmonics", "5", "--duration", "30", "--out", path});
  p.waitForFinished(60000);
  return p.exitCode() == 0 ? path : QString();
}

QStringList recordArgs(const Devsim& d, const QString& program, const QString& out,
                       const QString& format) {
  return {"record", "--stand",   d.stand, "--sensor", d.sensor, "--sensor-format",
          format,   "--program", program, "--out",    out};
}

QString sessionInfo(const QString& path) {
  QProcess p;
  p.start(ROLLBENCH_CLI, {"session", "info", path});
  p.waitForFinished(30000);
  return QString::fromUtf8(p.readAllStandardOutput());
}

}  // namespace

class TestCliRecord : public QObject {
  Q_OBJECT
 private slots:
  void signalStopsUnderControl_data();
  void signalStopsUnderControl();
  void wrongSentenceTypeFails();
};

void TestCliRecord::signalStopsUnderControl_data() {
  QTest::addColumn<int>("signo");
  QTest::addColumn<int>("exitCode");
  QTest::addColumn<QString>("reason");
  QTest::newRow("Ctrl-C") << int(SIGINT) << 130 << "stopped by SIGINT (Ctrl-C)";
  QTest::newRow("SIGTERM") << int(SIGTERM) << 143 << "stopped by SIGTERM";
  QTest::newRow("SIGHUP") << int(SIGHUP) << 129 << "stopped by SIGHUP";
}

// The signal 1 s into the run: STOP reaches the stand after it (the command log), the stand
// comes to rest by its ramp (no ESTOP), the session says interrupted with the signal.
void TestCliRecord::signalStopsUnderControl() {
  QFETCH(int, signo);
  QFETCH(int, exitCode);
  QFETCH(QString, reason);
  QTemporaryDir dir;
  const QString program = writeProgram(dir), log = dir.filePath("commands.log");
  QVERIFY(!program.isEmpty());
  Devsim devsim({"--sensor", "psxn23", "--command-log", log});
  QVERIFY(!devsim.sensor.isEmpty());
  const QString out = dir.filePath("run.rbsession");
  QProcess record;
  record.start(ROLLBENCH_CLI, recordArgs(devsim, program, out, "psxn23"));
  QByteArray err;
  QVERIFY(QTest::qWaitFor(
      [&] {
        record.waitForReadyRead(100);
        err += record.readAllStandardError();
        return err.contains("#E,100,run started") || record.state() == QProcess::NotRunning;
      },
      20000));
  QTest::qWait(1000);
  ::kill(static_cast<pid_t>(record.processId()), signo);
  QVERIFY(record.waitForFinished(20000));
  QCOMPARE(record.exitStatus(), QProcess::NormalExit);
  QCOMPARE(record.exitCode(), exitCode);
  QVERIFY2(QString::fromUtf8(record.readAllStandardOutput()).contains("interrupted"),
           "no outcome line");
  const QString info = sessionInfo(out);
  QVERIFY2(info.contains(QRegularExpression("interrupted .*" + QRegularExpression::escape(reason))),
           qPrintable(info));
  QFile f(log);
  QVERIFY(f.open(QIODevice::ReadOnly));
  const QString commands = QString::fromUtf8(f.readAll());
  QVERIFY2(commands.contains(QRegularExpression(" STOP\\n")), qPrintable(commands.right(400)));
  QVERIFY2(!commands.contains(" ESTOP"), qPrintable(commands.right(400)));
}

// The case: the sensor sends $PHTRO, record expects $PSXN,23: never "completed", exit 1.
void TestCliRecord::wrongSentenceTypeFails() {
  QTemporaryDir dir;
  const QString program = writeProgram(dir);
  Devsim devsim({"--sensor", "phtro"});
  QVERIFY(!devsim.sensor.isEmpty());
  QProcess record;
  record.start(ROLLBENCH_CLI,
               recordArgs(devsim, program, dir.filePath("wrong.rbsession"), "psxn23"));
  QVERIFY(record.waitForFinished(30000));
  QCOMPARE(record.exitCode(), 1);
  const QString out = QString::fromUtf8(record.readAllStandardOutput());
  QVERIFY2(out.contains(QRegularExpression(
               "^interrupted: .*expected \\$PSXN,23; received \\d+ \\$PHTRO sentences")),
           qPrintable(out));
}

QTEST_MAIN(TestCliRecord)
#include "tst_cli_record.moc"
