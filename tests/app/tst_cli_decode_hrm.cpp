// rollbench-cli decode --format hrm: the CSV columns of the contract, status V kept and counted,
// bad sentences counted and the first one named by file and line, other sentences ignored.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

class TestCliDecodeHrm : public QObject {
  Q_OBJECT
 private slots:
  void decodesAMixedLog() {
    QTemporaryDir dir;
    const QString log = dir.filePath("hrm.log"), csv = dir.filePath("hrm.csv");
    QFile f(log);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(
        "2026-01-02T03:04:05.000000Z $IIHRM,-3.2,12.5,8.4,7.9,A,15.2,14.8,083000.00,16,12*24\r\n"
        "2026-01-02T03:04:06.000000Z $IIXDR,A,2.1,D,HEEL*62\r\n"
        "2026-01-02T03:04:06.500000Z $IIHRM,,,,,V,,,,,*01\r\n"
        "2026-01-02T03:04:07.000000Z $IIHRM,2.0,10.1,4.0,4.5,A*0E\r\n"
        "2026-01-02T03:04:08.000000Z $IIHRM,2.0,10.1,4.0,4.5,A*0D\r\n");
    f.close();
    QProcess p;
    p.start(ROLLBENCH_CLI, {"decode", "--format", "hrm", "--input", log, "--out", csv, "--json"});
    QVERIFY(p.waitForFinished(30000));
    QCOMPARE(p.exitCode(), 0);
    const auto o = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
    QCOMPARE(o["frames"].toInt(), 3);
    QCOMPARE(o["invalid_frames"].toInt(), 1);
    QCOMPARE(o["bad_frames"].toInt(), 1);
    QCOMPARE(o["ignored_lines"].toInt(), 1);
    QVERIFY2(QString(p.readAllStandardError()).contains(log + ":4: checksum"),
             "first bad sentence named");
    QFile out(csv);
    QVERIFY(out.open(QIODevice::ReadOnly));
    const auto lines = QString(out.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines[0],
             QString("time_s,heel_deg,roll_period_s,roll_amp_port_deg,roll_amp_stbd_deg,status"));
    QCOMPARE(lines[1], QString("0.000000,-3.2,12.5,8.4,7.9,A"));
    QCOMPARE(lines[2], QString("1.500000,,,,,V"));
    QCOMPARE(lines[3], QString("3.000000,2,10.1,4,4.5,A"));
  }
};

QTEST_APPLESS_MAIN(TestCliDecodeHrm)
#include "tst_cli_decode_hrm.moc"
