// Bad input the CLI must refuse with exit 2 and a message naming what is wrong, never a crash
// or a silent run (issue 12, "Bad input, still open").
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

class TestCliBadInput : public QObject {
  Q_OBJECT
 private slots:
  void refused_data();
  void refused();
};

void TestCliBadInput::refused_data() {
  QTest::addColumn<QStringList>("args");
  QTest::addColumn<QString>("message");  // %1: the directory, %2: a small valid text file
  const QString dirMessage = "%1: is a directory, not a file";
  QTest::newRow("analyze, a directory")
      << QStringList{"analyze", "--reference", "%1", "--device", "%1"} << dirMessage;
  QTest::newRow("spectrum, a directory") << QStringList{"spectrum", "--input", "%1"} << dirMessage;
  QTest::newRow("linearity, a directory")
      << QStringList{"linearity", "--reference", "%1", "--device", "%1", "--period", "5"}
      << dirMessage;
  QTest::newRow("synthesize, a directory")
      << QStringList{"synthesize", "--target", "%1", "--out", "%1/p.json"} << dirMessage;
  QTest::newRow("synthesize --duration 1e9")
      << QStringList{"synthesize", "--model",        "pm",       "--hs",
                     "3",          "--tp",           "9",        "--roll-period",
                     "8",          "--roll-damping", "0.1",      "--duration",
                     "1e9",        "--out",          "%1/p.json"}
      << "--duration 1e9: a program lasts more than 0 and at most 86400 s (24 h)";
  QTest::newRow("decode --ascii-scale nan")
      << QStringList{"decode",  "--format", "ascii", "--ascii-scale", "nan",
                     "--input", "%2",       "--out", "%1/d.csv"}
      << "'ascii_scale' (--ascii-scale): must be a finite number other than zero";
  QTest::newRow("linearity --until -5")
      << QStringList{"linearity", "--reference", "%2",      "--device", "%2",
                     "--period",  "5",           "--until", "-5"}
      << "--until -5: must be a time after the start (> 0 s)";
}

void TestCliBadInput::refused() {
  QFETCH(QStringList, args);
  QFETCH(QString, message);
  QTemporaryDir dir;
  const QString text = dir.filePath("roll.txt");
  QFile f(text);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write("t,roll\n0,1.5\n0.1,1.6\n");
  f.close();
  for (auto& a : args) a = a.arg(dir.path(), text);
  QProcess p;
  p.start(ROLLBENCH_CLI, args);
  QVERIFY(p.waitForFinished(60000));
  const QString err = QString::fromUtf8(p.readAllStandardError());
  QCOMPARE(p.exitStatus(), QProcess::NormalExit);
  QVERIFY2(p.exitCode() == 2, qPrintable(QString::number(p.exitCode()) + ": " + err));
  QVERIFY2(err.contains(message.arg(dir.path())), qPrintable(err));
  QVERIFY(!QFile::exists(dir.filePath("p.json")) && !QFile::exists(dir.filePath("d.csv")));
}

QTEST_GUILESS_MAIN(TestCliBadInput)
#include "tst_cli_bad_input.moc"
