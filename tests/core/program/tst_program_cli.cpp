// rollbench-cli spectrum / synthesize / linearity: the forms and JSON keys scripts depend on.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>
#include <cmath>
#include <numbers>

#include "json/program_json.h"
#include "test_targets.h"

namespace {

struct Result {
  int code = -1;
  QByteArray out, err;
  QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

Result cli(const QStringList& args) {
  QProcess p;
  p.start(ROLLBENCH_CLI, args);
  p.waitForFinished(120000);
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
          p.readAllStandardError()};
}

// A harmonic run: the device has gain K and phase phi (deg) against the reference, 20 Hz, 120 s.
void writeRun(const QString& ref, const QString& dev, double period, double gain, double phaseDeg) {
  QFile r(ref), d(dev);
  QVERIFY(r.open(QIODevice::WriteOnly) && d.open(QIODevice::WriteOnly));
  QTextStream rs(&r), ds(&d);
  rs.setRealNumberPrecision(12);
  ds.setRealNumberPrecision(12);
  rs << "time_s,angle_deg\n";
  ds << "time_s,angle_deg\n";
  for (int i = 0; i <= 2400; ++i) {
    const double t = i / 20.0, w = 2.0 * std::numbers::pi / period;
    rs << t << ',' << 5.0 * std::sin(w * t) << '\n';
    ds << t << ',' << gain * 5.0 * std::sin(w * t + phaseDeg * std::numbers::pi / 180.0) << '\n';
  }
}

}  // namespace

class TestProgramCli : public QObject {
  Q_OBJECT
 private slots:
  void spectrumOfTheLmg1903Record() {
    RB_REQUIRE_DATA(rb::program::testing::lmg1903Path());
    const auto r = cli({"spectrum", "--input", rb::program::testing::lmg1903Path(), "--column",
                        "roll_deg", "--json"});
    QCOMPARE(r.code, 0);
    const QJsonObject o = r.json();
    for (const char* key : {"sample_rate_hz", "duration_s", "significant_amplitude_deg",
                            "peak_period_s", "mean_period_s", "psd", "amplitude_spectrum"})
      QVERIFY2(o.contains(key), key);
    QVERIFY(o["psd"].toObject().contains("frequency_hz") &&
            o["psd"].toObject().contains("density_deg2_per_hz"));
    QVERIFY(o["amplitude_spectrum"].toObject()["amplitude_deg"].toArray().size() > 100);
    // PROVENANCE.txt: roll period ~14.7 s (periodogram peak 0.0675 Hz).
    QVERIFY(std::abs(o["peak_period_s"].toDouble() - 14.7) < 0.6);
    QCOMPARE(o["sample_rate_hz"].toDouble(), 1.0);
  }

  void synthesizeFromAModel() {
    const QTemporaryDir dir;
    const QString prog = dir.filePath("p.json"), wave = dir.filePath("w.csv");
    const auto r =
        cli({"synthesize", "--model",     "jonswap", "--hs",          "3",   "--tp",
             "10",         "--gamma",     "3.3",     "--roll-period", "12",  "--roll-damping",
             "0.08",       "--harmonics", "40",      "--duration",    "600", "--max-rate",
             "3",          "--seed",      "7",       "--out",         prog,  "--waveform-out",
             wave,         "--rate",      "10",      "--json"});
    QVERIFY2(r.code == 0, r.err.constData());
    const QJsonObject o = r.json();
    for (const char* key : {"harmonics", "crest_factor", "peak_angle_deg", "peak_rate_dps",
                            "peak_acc_dps2", "band_error_db_max", "scaled", "warnings"})
      QVERIFY2(o.contains(key), key);
    QCOMPARE(o["harmonics"].toInt(), 40);
    QVERIFY(o["peak_rate_dps"].toDouble() <= 3.0);
    QVERIFY(o["scaled"].toBool());
    QVERIFY(!o["warnings"].toArray().isEmpty());
    const auto program = rb::json::loadProgramFile(prog);
    QCOMPARE(program.harmonics.size(), std::size_t(40));
    QFile csv(wave);
    QVERIFY(csv.open(QIODevice::ReadOnly));
    QCOMPARE(csv.readLine().trimmed(), QByteArray("time_s,angle_deg,rate_dps,acc_dps2"));
    int rows = 0;
    while (!csv.readLine().isEmpty()) ++rows;
    QCOMPARE(rows, 6001);  // 600 s at 10 Hz, both ends
  }

  void synthesizeFromTheRecord() {
    RB_REQUIRE_DATA(rb::program::testing::lmg1903Path());
    const QTemporaryDir dir;
    const auto r = cli({"synthesize", "--target", rb::program::testing::lmg1903Path(), "--column",
                        "roll_deg", "--out", dir.filePath("p.json"), "--json"});
    QVERIFY2(r.code == 0, r.err.constData());
    QVERIFY(r.json()["band_error_db_max"].toDouble() <= 0.5);
    QCOMPARE(r.json()["scaled"].toBool(), false);
    // Random phases by default, the drawn seed in the report and in the program; that seed
    // makes the same program again.
    const QJsonObject phases = r.json()["phases"].toObject();
    QCOMPARE(phases["method"].toString(), QString("random"));
    QVERIFY(phases.contains("seed"));
    const auto first = rb::json::loadProgramFile(dir.filePath("p.json"));
    QCOMPARE(first.phases.seed.value_or(0), std::uint64_t(phases["seed"].toInteger()));
    const auto again =
        cli({"synthesize", "--target", rb::program::testing::lmg1903Path(), "--column", "roll_deg",
             "--seed", QString::number(phases["seed"].toInteger()), "--out", dir.filePath("q.json"),
             "--json"});
    QVERIFY2(again.code == 0, again.err.constData());
    const auto second = rb::json::loadProgramFile(dir.filePath("q.json"));
    QCOMPARE(second.harmonics.front().phase_rad, first.harmonics.front().phase_rad);
    const auto schroeder =
        cli({"synthesize", "--target", rb::program::testing::lmg1903Path(), "--column", "roll_deg",
             "--phases", "minimum-crest", "--out", dir.filePath("s.json"), "--json"});
    QVERIFY2(schroeder.code == 0, schroeder.err.constData());
    QCOMPARE(schroeder.json()["phases"].toObject()["method"].toString(), QString("minimum crest"));
    QVERIFY(schroeder.json()["crest_factor"].toDouble() < r.json()["crest_factor"].toDouble());
  }

  void refusalAndBadInput_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("message");
    const QStringList model{"synthesize", "--model",       "pm", "--hs",           "4",  "--tp",
                            "9",          "--roll-period", "10", "--roll-damping", "0.1"};
    QTest::newRow("refused: limit binds, no scaling")
        << (model + QStringList{"--max-angle", "0.5", "--no-scaling", "--out", "/tmp/never.json"})
        << 1 << "refused";
    QTest::newRow("no --out") << model << 2 << "--out is required";
    QTest::newRow("both target and model")
        << (model + QStringList{"--target", "x.csv", "--out", "/tmp/never.json"}) << 2
        << "either --target";
    QTest::newRow("unknown model")
        << QStringList{"synthesize", "--model", "bretschneider", "--out", "/tmp/n.json"} << 2
        << "expected pm or jonswap";
    QTest::newRow("unknown phases")
        << (model + QStringList{"--phases", "zero", "--out", "/tmp/never.json"}) << 2
        << "expected random or minimum-crest";
    QTest::newRow("a seed without random phases")
        << (model +
            QStringList{"--phases", "minimum-crest", "--seed", "3", "--out", "/tmp/never.json"})
        << 2 << "--seed is for random phases only";
    QTest::newRow("missing record")
        << QStringList{"spectrum", "--input", "/nonexistent.csv"} << 2 << "nonexistent.csv";
    QTest::newRow("linearity without period")
        << QStringList{"linearity", "--reference", "a.csv", "--device", "b.csv"} << 2
        << "--period is required";
    QTest::newRow("linearity --drift --no-drift")
        << QStringList{"linearity", "--reference", "a.csv",   "--device",  "b.csv",
                       "--period",  "5",           "--drift", "--no-drift"}
        << 2 << "exclude each other";
  }
  void refusalAndBadInput() {
    QFETCH(QStringList, args);
    QFETCH(int, code);
    QFETCH(QString, message);
    const auto r = cli(args);
    QCOMPARE(r.code, code);
    QVERIFY2(QString(r.err).contains(message), r.err.constData());
  }

  void linearityOfAHarmonicRun_data() {
    QTest::addColumn<double>("gain");
    QTest::addColumn<int>("code");
    QTest::newRow("K 0.995: passes") << 0.995 << 0;
    QTest::newRow("K 0.97: fails the 0.01 tolerance") << 0.97 << 1;
  }
  void linearityOfAHarmonicRun() {
    QFETCH(double, gain);
    QFETCH(int, code);
    const QTemporaryDir dir;
    const QString ref = dir.filePath("ref.csv"), dev = dir.filePath("dev.csv");
    writeRun(ref, dev, 5.0, gain, -2.0);
    const auto r =
        cli({"linearity", "--reference", ref, "--device", dev, "--period", "5", "--json"});
    QCOMPARE(r.code, code);
    const QJsonObject o = r.json();
    for (const char* key : {"gain", "phase_deg", "amplitude_reference_deg", "amplitude_device_deg",
                            "residual_deg", "u_gain", "u_phase_deg", "u_dof", "decision"})
      QVERIFY2(o.contains(key), key);
    QCOMPARE(o["decision"].toString(), QString(code == 0 ? "pass" : "fail"));
    // Noise-free run on whole cycles: exact to the printed precision (12 digits).
    QVERIFY(std::abs(o["gain"].toDouble() - gain) < 1e-9);
    QVERIFY(std::abs(o["phase_deg"].toDouble() + 2.0) < 1e-7);
    QVERIFY(std::abs(o["amplitude_reference_deg"].toDouble() - 5.0) < 1e-9);
    // Without the drift term the same exact run gives the same K.
    const auto noDrift = cli({"linearity", "--reference", ref, "--device", dev, "--period", "5",
                              "--no-drift", "--json"});
    QVERIFY(std::abs(noDrift.json()["gain"].toDouble() - gain) < 1e-9);
  }
};

QTEST_APPLESS_MAIN(TestProgramCli)
#include "tst_program_cli.moc"
