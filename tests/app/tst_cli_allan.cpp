// rollbench-cli allan as scripts use it: the JSON keys, agreement with Stable32 through the
// whole command (PHASE.DAT, tests/data/oracles), CSV input with a time column, and bad input.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <random>

#include "cli_run.h"

namespace {

using Run = rb::test::ProcessRun;
using rb::test::cli;

const QString kPhaseDat =
    QStringLiteral(ROLLBENCH_TEST_DATA "/oracles/allantools_phasedat_stable32/PHASE.DAT");

}  // namespace

class TestCliAllan : public QObject {
  Q_OBJECT
 private slots:
  // PHASE.DAT as phase data, ADEV octave: Stable32 1.60 (phase_dat_adev_octave.txt) prints
  // 0.29223 (n 999), 0.20510, 0.14943 at tau 1, 2, 4 with alpha 0 and the interval
  // [0.28515, 0.29987] at tau 1. Tolerances: sigma 2e-4, bounds 1e-2 (relative).
  void phaseDatThroughTheCommand() {
    QVERIFY2(QFile::exists(kPhaseDat), qPrintable("missing " + kPhaseDat));
    const auto r =
        cli({"allan", "--input", kPhaseDat, "--data", "phase", "--deviation", "adev", "--json"});
    QCOMPARE(r.exitCode, 0);
    const auto o = QJsonDocument::fromJson(r.out).object();
    for (const char* key : {"tau_s", "sigma", "n", "ci68", "alpha", "noise"})
      QVERIFY2(o.contains(key), key);
    const auto sigma = o["sigma"].toArray();
    const double expected[] = {0.29223, 0.20510, 0.14943};
    for (int i = 0; i < 3; ++i)
      QVERIFY2(std::fabs(sigma[i].toDouble() / expected[i] - 1) < 2e-4,
               qPrintable(QString::number(i)));
    QCOMPARE(o["n"].toArray()[0].toInt(), 999);
    QCOMPARE(o["alpha"].toArray()[0].toInt(), 0);
    const auto ci = o["ci68"].toObject();
    QVERIFY(std::fabs(ci["lower"].toArray()[0].toDouble() / 0.28515 - 1) < 1e-2);
    QVERIFY(std::fabs(ci["upper"].toArray()[0].toDouble() / 0.29987 - 1) < 1e-2);
    for (const char* key : {"white_noise", "bias_instability", "random_walk", "model"})
      QVERIFY2(o["noise"].toObject().contains(key), key);
  }

  // An angle record at rest as a CSV with a time column at 10 Hz: white angle noise of
  // 0.02 deg, so N = 0.02 sqrt(0.1 s) = 6.32e-3 deg s^1/2; the fitted N within 10 % (the
  // 68 % interval of one record of 6000 samples is about +-3 % at the first taus).
  void csvWithTimeColumn() {
    QTemporaryDir dir;
    const QString path = dir.filePath("rest.csv");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g(0.0, 0.02);
    f.write("time_s,roll_deg\n");
    for (int i = 0; i < 6000; ++i)
      f.write(QByteArray::number(i * 0.1, 'f', 3) + "," +
              QByteArray::number(1.5 + g(rng), 'g', 10) + "\n");
    f.close();
    const auto r = cli({"allan", "--input", path, "--column", "roll_deg", "--json"});
    QCOMPARE(r.exitCode, 0);
    const auto o = QJsonDocument::fromJson(r.out).object();
    QVERIFY(std::fabs(o["rate_hz"].toDouble() - 10.0) < 1e-6);  // from the time column
    const auto white = o["noise"].toObject()["white_noise"].toObject();
    QVERIFY2(std::fabs(white["value"].toDouble() / (0.02 * std::sqrt(0.1)) - 1) < 0.10,
             r.out.constData());
    QCOMPARE(white["unit"].toString(), QString("deg*s^0.5"));
  }

  void badInput_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("missing file") << QStringList{"allan", "--input", "/nonexistent/x.txt"}
                                  << "/nonexistent/x.txt";
    QTest::newRow("directory") << QStringList{"allan", "--input", "/tmp"} << "/tmp";
    QTest::newRow("deviation") << QStringList{"allan", "--input", kPhaseDat, "--deviation", "xdev"}
                               << "xdev";
    QTest::newRow("taus") << QStringList{"allan", "--input", kPhaseDat, "--taus", "weekly"}
                          << "--taus";
    QTest::newRow("rate") << QStringList{"allan", "--input", kPhaseDat, "--rate", "-1"} << "--rate";
    QTest::newRow("alpha") << QStringList{"allan", "--input", kPhaseDat, "--alpha", "5"}
                           << "--alpha";
  }
  void badInput() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const auto r = cli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString(r.err).contains(message), r.err.constData());
  }

  void notANumberNamesTheLine() {
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.txt");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("# header\n0.1\n0.2\nabc\n");
    f.close();
    const auto r = cli({"allan", "--input", path});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString(r.err).contains(path + ":4"), r.err.constData());
  }
};

QTEST_APPLESS_MAIN(TestCliAllan)
#include "tst_cli_allan.moc"
