// rollbench-cli analyze as scripts use it: the JSON contract, the text summary, the PSD file,
// and bad input (a message naming the file, a non-zero exit, never a crash).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_run.h"
#include "test_data.h"

namespace {

using Run = rb::test::ProcessRun;
using rb::test::cli;

QString seapath(const char* unit) {
  return rb::test::dataPath(
      QStringLiteral("field/openrvdas_NBP1406_%1/psxn23_roll_pitch_heading_heave.csv")
          .arg(QLatin1String(unit)));
}

// analyze --json of the two Seapath units' roll.
QStringList seapathJsonArgs() {
  return {"analyze",
          "--reference",
          seapath("seapath330"),
          "--device",
          seapath("seapath200"),
          "--column",
          "roll_deg",
          "--json"};
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& content) {
  const QString path = dir.filePath(name);
  QFile f(path);
  f.open(QIODevice::WriteOnly);
  f.write(content);
  return path;
}

}  // namespace

class TestCliAnalyze : public QObject {
  Q_OBJECT
 private slots:
  void jsonHasEveryContractKey() {
    QTemporaryDir dir;
    const QString psd = dir.filePath("psd.csv");
    RB_REQUIRE_DATA(seapath("seapath330"));
    RB_REQUIRE_DATA(seapath("seapath200"));
    const auto r =
        cli({"analyze", "--reference", seapath("seapath330"), "--device", seapath("seapath200"),
             "--column", "roll_deg", "--band", "0.05:0.3", "--json", "--psd-out", psd});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    for (const char* key :
         {"samples", "sample_rate_hz", "duration_s", "bias_deg", "error_variance_deg2",
          "error_rms_deg", "error_rms_ci95_deg", "sample_rms_deg", "welch_rms_deg", "band_rms_deg",
          "latency_s", "motion_correlated_share", "max_lag_s", "window", "diagnostics", "psd"})
      QVERIFY2(o.contains(key), key);
    for (const char* key : {"drift_share", "hf_noise_share", "flags", "peaks"})
      QVERIFY2(o["diagnostics"].toObject().contains(key), key);
    QCOMPARE(o["error_rms_ci95_deg"].toArray().size(), 2);
    QCOMPARE(o["window"].toString(), QString("tukey"));
    const auto f = o["psd"].toObject()["frequency_hz"].toArray();
    QCOMPARE(f.size(), o["psd"].toObject()["density_deg2_per_hz"].toArray().size());
    QVERIFY(std::fabs(o["bias_deg"].toDouble() - 0.228) < 0.005);  // PROVENANCE.txt
    QFile csv(psd);
    QVERIFY(csv.open(QIODevice::ReadOnly));
    QCOMPARE(csv.readLine().trimmed(), QByteArray("frequency_hz,density_deg2_per_hz"));
    int rows = 0;
    while (!csv.readLine().isEmpty()) ++rows;
    QCOMPARE(rows, f.size());
  }

  // A JSON that cannot be written (a full disk) is an error, never a success with no output.
  void unwritableJsonFails_data() {
    QTest::addColumn<QString>("psd");
    QTest::newRow("with the PSD") << QString();
    QTest::newRow("without it: a few kB") << QString("--no-psd");
  }
  void unwritableJsonFails() {
    QFETCH(QString, psd);
    RB_REQUIRE_DATA(seapath("seapath330"));
    RB_REQUIRE_DATA(seapath("seapath200"));
    QStringList args = seapathJsonArgs();
    if (!psd.isEmpty()) args << psd;
    QProcess p;
    p.setStandardOutputFile(QStringLiteral("/dev/full"));
    p.start(QStringLiteral(ROLLBENCH_CLI), args);
    QVERIFY(p.waitForFinished(120000));
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);
    QVERIFY(p.exitCode() != 0);
    QVERIFY2(p.readAllStandardError().contains("cannot write the JSON"), "no message");
  }

  // --no-psd leaves only the PSD out; the numbers are those of the full object.
  void noPsdLeavesOnlyThePsdOut() {
    const QStringList args = seapathJsonArgs();
    const auto full = cli(args);
    const auto lean = cli(args + QStringList{"--no-psd"});
    QCOMPARE(full.exitCode, 0);
    QCOMPARE(lean.exitCode, 0);
    QJsonObject expected = QJsonDocument::fromJson(full.out).object();
    QVERIFY(expected.contains("psd"));
    expected.remove("psd");
    QCOMPARE(QJsonDocument::fromJson(lean.out).object(), expected);
  }

  void summaryIsReadable() {
    RB_REQUIRE_DATA(seapath("seapath330"));
    RB_REQUIRE_DATA(seapath("seapath200"));
    const auto r = cli({"analyze", "--reference", seapath("seapath330"), "--device",
                        seapath("seapath200"), "--window", "parzen", "--max-lag", "40"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("Error RMS"));
    QVERIFY(r.out.contains("parzen window"));
    QVERIFY(r.out.contains("M = 40 samples"));
  }

  void badInputFailsCleanly_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("message");
    QTest::newRow("empty") << QByteArray() << "the file is empty";
    QTest::newRow("header only") << QByteArray("time,roll\n") << "no data rows";
    QTest::newRow("one row") << QByteArray("time,roll\n0,1\n") << "fewer than 2 samples";
    // 3 s of a 1 Hz device: shorter than the band-limited interpolator's reach.
    QTest::newRow("few rows") << QByteArray("time,roll\n0,1\n1,2\n2,3\n") << "overlap by less than";
    QTest::newRow("NaN") << QByteArray("time,roll\n0,1\n1,NaN\n") << "not a finite number";
    QTest::newRow("text") << QByteArray("time,roll\n0,1\n1,x1\n") << "'x1' is not a number";
    QTest::newRow("non-monotonic") << QByteArray("time,roll\n5,1\n4,1\n") << "is not after";
    QTest::newRow("garbage") << QByteArray("\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", 16)
                             << "not a text file";
    QTest::newRow("absurd") << QByteArray("time,roll\n0,1\n1,99999\n") << "outside";
    QTest::newRow("no overlap") << QByteArray("time,roll\n100000,1\n100001,2\n")
                                << "do not overlap";
  }
  void badInputFailsCleanly() {
    QFETCH(QByteArray, content);
    QFETCH(QString, message);
    QTemporaryDir dir;
    QByteArray good = "time,roll\n";
    for (int i = 0; i < 100; ++i)
      good += QByteArray::number(i) + "," + QByteArray::number(i % 7) + "\n";
    const QString ref = writeFile(dir, "ref.csv", good);
    const QString dev = writeFile(dir, "dev.csv", content);
    const auto r = cli({"analyze", "--reference", ref, "--device", dev});
    QCOMPARE(r.status, QProcess::NormalExit);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString(r.err).contains(message), r.err.constData());
    QVERIFY2(QString(r.err).contains("dev.csv"), r.err.constData());
  }

  void missingFileAndBadOptions_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("missing file") << QStringList{"--reference", "/no/such.csv", "--device",
                                                 "/no/such.csv"}
                                  << "/no/such.csv: cannot open";
    QTest::newRow("missing --device")
        << QStringList{"--reference", "/no/such.csv"} << "--device is required";
    QTest::newRow("bad window") << QStringList{"--reference", "a",        "--device",
                                               "b",           "--window", "hamming"}
                                << "expected tukey, parzen, bartlett or none";
    QTest::newRow("bad band") << QStringList{"--reference", "a", "--device", "b", "--band", "3:1"}
                              << "LO:HI";
    QTest::newRow("unknown option") << QStringList{"--frobnicate"} << "Unknown option";
  }
  void missingFileAndBadOptions() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const auto r = cli(QStringList{"analyze"} + args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString(r.err).contains(message), r.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestCliAnalyze)
#include "tst_cli_analyze.moc"
