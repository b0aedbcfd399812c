// rollbench-cli predict (issue 15), run as a user runs it: a stand run of a pure-gain sensor with
// white noise (so sigma_pred^2 = (1 - K)^2 var(roll) + noise variance exactly), a PSD file, a sea
// model with the sea-state table, the real LMG1903 record, and bad input naming file and line.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTextStream>
#include <QtTest>
#include <cmath>
#include <numbers>
#include <random>

#include "cli_run.h"

namespace {

using Run = rb::test::ProcessRun;
using rb::test::cli;

constexpr double kGain = 0.95, kNoise = 0.02, kRate = 4.0;

void writeText(const QString& path, const QString& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Text));
  f.write(text.toUtf8());
}

// A stand run: a random-phase multisine 0.01 .. 1.5 Hz (lines every 0.005 Hz), 2400 s at 4 Hz.
void writeStandRun(const QString& ref, const QString& dev) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  std::normal_distribution<double> noise(0.0, kNoise);
  std::vector<double> phases;
  for (int k = 2; k <= 300; ++k) phases.push_back(phase(rng));
  const double a = 2.0 * std::sqrt(2.0 / static_cast<double>(phases.size()));
  QString r = "time_s,angle_deg\n", d = "time_s,angle_deg\n";
  for (int i = 0; i < static_cast<int>(2400 * kRate); ++i) {
    const double t = i / kRate;
    double x = 0.0;
    for (std::size_t k = 0; k < phases.size(); ++k)
      x += a * std::sin(2.0 * std::numbers::pi * (static_cast<double>(k) + 2.0) / 200.0 * t +
                        phases[k]);
    r += QString("%1,%2\n").arg(t, 0, 'f', 3).arg(x, 0, 'g', 12);
    d += QString("%1,%2\n").arg(t, 0, 'f', 3).arg(kGain * x + noise(rng), 0, 'g', 12);
  }
  writeText(ref, r);
  writeText(dev, d);
}

}  // namespace

class TestCliPredict : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString ref_, dev_;

  QStringList stand() const { return {"predict", "--reference", ref_, "--device", dev_}; }

  QJsonObject predict(const QStringList& condition) {
    const auto r = cli(stand() + condition + QStringList{"--json"});
    if (r.exitCode != 0) qWarning("%s", r.err.constData());
    return QJsonDocument::fromJson(r.out).object();
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    ref_ = dir_.filePath("ref.csv");
    dev_ = dir_.filePath("dev.csv");
    writeStandRun(ref_, dev_);
  }

  // A flat roll PSD of 2 deg^2/Hz over 0.05 .. 0.3 Hz: var(roll) = 0.5 deg^2.
  void spectrumFileIsAnalytic() {
    QString s = "# a flat roll spectrum\nfrequency_hz,density_deg2_per_hz\n";
    for (int j = 0; j <= 400; ++j) {
      const double f = j * 0.001;
      s += QString("%1,%2\n").arg(f).arg(f >= 0.05 && f <= 0.3 ? 2.0 : 0.0);
    }
    writeText(dir_.filePath("flat.csv"), s);
    const QJsonObject o = predict({"--spectrum", dir_.filePath("flat.csv")});
    for (const char* key : {"predicted_error_rms_deg", "uncertainty", "motion_deg", "noise_deg",
                            "uncovered_share", "roll_rms_deg", "roll_peak_period_s"})
      QVERIFY2(o.contains(key), key);
    const double var = o["roll_rms_deg"].toDouble() * o["roll_rms_deg"].toDouble();
    QVERIFY2(std::abs(var - 0.5) < 0.005, qPrintable(QString::number(var)));
    const double truth = std::sqrt(std::pow(1.0 - kGain, 2) * var + kNoise * kNoise);
    const double sigma = o["predicted_error_rms_deg"].toDouble();
    const double U = o["uncertainty"].toObject()["expanded_deg"].toDouble();
    qInfo("flat PSD: predicted %.5f deg, U %.5f, analytic %.5f", sigma, U, truth);
    QVERIFY(std::abs(sigma - truth) < 0.03 * truth);
    QVERIFY(std::abs(sigma - truth) <= U);
    QVERIFY(o["uncovered_share"].toDouble() < 1e-9);
    const QJsonArray budget = o["uncertainty"].toObject()["budget"].toArray();
    QCOMPARE(budget.size(), 3);
    for (const char* key : {"combined_deg", "effective_dof", "coverage_factor", "expanded_deg"})
      QVERIFY2(o["uncertainty"].toObject().contains(key), key);
  }

  // A ship's lever arm of 5 m: H grows by (1 + 5 w^2 / g), so sigma grows; 0 on both: unchanged.
  void leverArmMovesH() {
    const QStringList sea{"--model",       "jonswap", "--hs",           "3",   "--tp", "9",
                          "--roll-period", "12",      "--roll-damping", "0.08"};
    const double base = predict(sea)["predicted_error_rms_deg"].toDouble();
    const double same = predict(sea + QStringList{"--stand-lever-arm", "0", "--ship-lever-arm",
                                                  "0"})["predicted_error_rms_deg"]
                            .toDouble();
    QCOMPARE(same, base);
    const double high = predict(sea + QStringList{"--stand-lever-arm", "0", "--ship-lever-arm",
                                                  "5"})["predicted_error_rms_deg"]
                            .toDouble();
    QVERIFY(high > base);
    QCOMPARE(cli(stand() + sea + QStringList{"--ship-lever-arm", "5"}).exitCode, 2);
  }

  void seaModelWithTheTable() {
    const QJsonObject o = predict({"--model", "jonswap", "--hs", "3", "--tp", "9", "--roll-period",
                                   "12", "--roll-damping", "0.08", "--sea-states"});
    QVERIFY(o["predicted_error_rms_deg"].toDouble() > kNoise);
    const QJsonArray rows = o["sea_states"].toObject()["rows"].toArray();
    QCOMPARE(rows.size(), 54);
    // The table's Hs 3 m, Tp 9 s is the single prediction.
    for (const auto& v : rows) {
      const QJsonObject r = v.toObject();
      if (r["hs_m"].toDouble() == 3.0 && r["tp_s"].toDouble() == 9.0)
        QCOMPARE(r["predicted_error_rms_deg"].toDouble(), o["predicted_error_rms_deg"].toDouble());
    }
    // Linear roll: the motion term grows with Hs at a fixed Tp.
    QVERIFY(rows[45].toObject()["predicted_error_rms_deg"].toDouble() >
            rows[0].toObject()["predicted_error_rms_deg"].toDouble());
  }

  void fieldRecord() {
    const QString field = QString(ROLLBENCH_TEST_DATA) +
                          "/field/openrvdas_LMG1903_seapath/psxn23_roll_pitch_heading_heave.csv";
    const QJsonObject o =
        predict({"--field", field, "--column", "roll_deg", "--time-column", "t_rel_s"});
    // PROVENANCE.txt: roll std 1.0749 deg; peak period 14.7 s (tst_record_spectrum).
    QVERIFY(std::abs(o["roll_rms_deg"].toDouble() - 1.0749) < 0.01);
    QVERIFY(std::abs(o["roll_peak_period_s"].toDouble() - 14.7) < 0.6);
    QVERIFY(o["uncertainty"].toObject()["budget"].toArray()[2].toObject()["u_deg"].toDouble() > 0);
  }

  void badInputNamesFileAndLine() {
    writeText(dir_.filePath("bad.csv"), "frequency_hz,density_deg2_per_hz\n0,0\n0.1,-3\n0.2,1\n");
    auto r = cli(stand() + QStringList{"--spectrum", dir_.filePath("bad.csv")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("bad.csv:3"), r.err.constData());
    r = cli(stand());  // no condition
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("--field, --spectrum or --model"));
    r = cli(stand() + QStringList{"--model", "jonswap", "--hs", "3", "--tp", "9", "--roll-period",
                                  "12", "--roll-damping", "0.08", "--spectrum",
                                  dir_.filePath("bad.csv")});
    QCOMPARE(r.exitCode, 2);
    r = cli({"predict", "--session", dir_.filePath("missing.rbsession"), "--model", "pm", "--hs",
             "2", "--tp", "8", "--roll-period", "10", "--roll-damping", "0.1"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("missing.rbsession"));
  }
};

QTEST_GUILESS_MAIN(TestCliPredict)
#include "tst_cli_predict.moc"
