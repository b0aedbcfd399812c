// rollbench-cli demo, the README's main job: the complete simulated test on the emulator's
// pseudo-terminals through the serial drivers must leave a session and a signed protocol that
// verify, with sigma inside its CI and 12 linearity points, for both plans (quick, the default,
// and paper).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "cli_run.h"

namespace {

using Run = rb::test::ProcessRun;

// Never the user's own certificate database.
Run run(const QString& program, const QStringList& args, const QString& nssDir, int timeout_ms) {
  return rb::test::runProcess(program, args, rb::test::environmentWithNss(nssDir), timeout_ms);
}

// The checks both plans share: sigma, the verdict, the session and the signed protocol.
void checkCommon(const QJsonObject& o, const QByteArray& out, const QString& nss) {
  for (const char* key : {"error_rms_deg", "error_rms_ci95_deg", "linearity", "verdict", "session",
                          "protocol", "plan", "stand_time_s", "uncertainty"})
    QVERIFY2(o.contains(key), key);
  const double sigma = o["error_rms_deg"].toDouble();
  const auto ci = o["error_rms_ci95_deg"].toArray();
  QVERIFY2(ci.at(0).toDouble() < sigma && sigma < ci.at(1).toDouble(), out.constData());
  // The "paper-inclinometer" preset (hardware/sim/sensor_model.cpp): y = K lag(x(t - d)) +
  // noise with K = 0.996, a 10 Hz first-order lag, d = 0.2 s and 0.05 deg white noise. The
  // noise alone is a floor of 0.05 deg; the delay adds (2 pi f d)^2 x^2 at every frequency, for
  // the LMG1903 roll (significant amplitude ~2.2 deg, 2 sigma_x; peak period ~15 s) all at its
  // peak (2 pi 0.2 / 15 s)^2 (1.09 deg)^2: sigma = sqrt(0.05^2 + 0.091^2) = 0.104; the part of
  // the spectrum below the peak can lower that by a few per cent, hence 0.95 of it.
  // The ceiling: the whole motion delayed by d + tau (0.216 s) at the roll band's upper edge
  // (0.2 Hz, above which the record holds < 5 % of its variance): sqrt(0.05^2 + 0.30^2) = 0.30.
  QVERIFY2(sigma > 0.104 * 0.95 && sigma < 0.30, out.constData());
  // The uncertainty object is the analysis's budget (json::budgetToJson): U = k u_c.
  const QJsonObject u = o["uncertainty"].toObject();
  const double expanded = u["expanded_deg"].toDouble();
  QVERIFY2(expanded > 0.0, out.constData());
  QVERIFY(std::abs(expanded - u["coverage_factor"].toDouble() * u["combined_deg"].toDouble()) <
          1e-12);
  QVERIFY(!u["budget"].toArray().isEmpty());

  // Only "pass" and "fail" can come out of a complete run (an adaptive stop is a planned end: the
  // run is complete); a failed linearity fails it.
  const QString verdict = o["verdict"].toString();
  QVERIFY2(verdict == "pass" || verdict == "fail", qPrintable(verdict));
  if (!o["linearity_pass"].toBool()) QCOMPARE(verdict, QString("fail"));

  const QString session = o["session"].toString(), protocol = o["protocol"].toString();
  QVERIFY(session.endsWith(".rbsession") && QFileInfo::exists(session));
  QVERIFY(protocol.endsWith(".pdf") && QFileInfo::exists(protocol));
  QCOMPARE(run(ROLLBENCH_CLI, {"session", "verify", session}, nss, 60000).exitCode, 0);
  const auto verify = run(ROLLBENCH_CLI, {"verify", protocol}, nss, 60000);
  QVERIFY2(verify.exitCode == 0, verify.out + verify.err);
  // poppler-utils is in scripts/setup.sh: a missing pdfsig is a broken setup, not a skip.
  const QString pdfsig = QStandardPaths::findExecutable("pdfsig");
  QVERIFY2(!pdfsig.isEmpty(), "pdfsig not found (poppler-utils, scripts/setup.sh)");
  const auto sig = run(pdfsig, {"-nocert", protocol}, nss, 60000);
  QVERIFY2(sig.out.contains("Signature is Valid"), sig.out.constData());
}

// The stand was at least where the test's programs and the field replay kept it, and the total
// stand time is the two parts'.
void checkStandTime(const QJsonObject& o, double testAtLeast, double replayAtLeast) {
  const double total = o["stand_time_s"].toDouble(), test = o["stand_time_test_s"].toDouble(),
               replay = o["stand_time_validation_s"].toDouble();
  QVERIFY2(test >= testAtLeast, qPrintable(QString::number(test)));
  QVERIFY2(replay >= replayAtLeast, qPrintable(QString::number(replay)));
  QVERIFY2(std::fabs(total - (test + replay)) <= 1e-9 * total, qPrintable(QString::number(total)));
}

// K = 0.996 / sqrt(1 + (f / 10 Hz)^2): 0.9955 .. 0.9960 over the grid's periods; the points' mean
// within `tolerance` of 0.9958.
void checkGainMean(const QJsonArray& points, const QJsonObject& o, double tolerance) {
  double gainSum = 0.0;
  for (const auto& p : points) gainSum += p.toObject()["gain"].toDouble();
  const double mean = gainSum / points.size();
  QVERIFY2(std::abs(mean - 0.9958) < tolerance,
           qPrintable(QString("%1 +- %2").arg(mean).arg(tolerance)));
  QVERIFY(std::abs(o["gain_mean"].toDouble() - mean) < 1e-12);
}

}  // namespace

class TestDemo : public QObject {
  Q_OBJECT
 private slots:
  // The default plan, quick: three multisine linearity runs and whole periods of the dynamic
  // program, stopped once U(sigma) is within 10 % of sigma.
  void quickPlan() {
    QTemporaryDir dir;
    const QString nss = dir.filePath("nss");
    const auto demo =
        run(ROLLBENCH_CLI, {"demo", "--out", dir.filePath("out"), "--json"}, nss, 600000);
    QVERIFY2(demo.exitCode == 0, demo.err.constData());
    const QJsonObject o = QJsonDocument::fromJson(demo.out).object();
    QCOMPARE(o["plan"].toString(), QString("quick"));
    checkCommon(o, demo.out, nss);
    if (QTest::currentTestFailed()) return;

    // Four tones (3, 5, 7, 10 s moved onto the 70 s grid: 70/23, 70/13, 7, 10 s) at three levels,
    // each point labelled with its tone's own amplitude (equal within a run, a level's third).
    const auto points = o["linearity"].toArray();
    QCOMPARE(points.size(), 12);
    QSet<QString> periods, grid;
    double u2 = 0.0;
    for (const auto& p : points) {
      const auto q = p.toObject();
      periods.insert(QString::number(q["period_s"].toDouble(), 'f', 3));
      grid.insert(QString("%1/%2")
                      .arg(q["period_s"].toDouble(), 0, 'f', 3)
                      .arg(q["amplitude_deg"].toDouble(), 0, 'f', 3));
      QVERIFY(q["u_gain"].toDouble() > 0.0);
      u2 += std::pow(q["u_gain"].toDouble(), 2);
    }
    QCOMPARE(periods, (QSet<QString>{"3.043", "5.385", "7.000", "10.000"}));
    QCOMPARE(grid.size(), 12);
    // The mean's standard uncertainty from the points' own u(K); 4 of it (and the lag's spread).
    checkGainMean(points, o, 4.0 * std::sqrt(u2) / points.size() + 5e-4);
    if (QTest::currentTestFailed()) return;

    // Stage 2: whole periods of 132 s (6 lines across LMG1903's 95 % band, 0.0487-0.0943 Hz).
    QCOMPARE(o["dynamic_period_s"].toDouble(), 132.0);
    const int planned = o["dynamic_periods_planned"].toInt();
    const int analysed = o["dynamic_periods_analysed"].toInt();
    QVERIFY(analysed >= 1 && analysed <= planned);
    const double sigma = o["error_rms_deg"].toDouble();
    const double expanded = o["uncertainty"].toObject()["expanded_deg"].toDouble();
    if (!o["adaptive_stop"].toString().isEmpty()) {
      QVERIFY(analysed < planned);
      // The session's analysis of the same whole periods as the stop's: U within 10 % of sigma
      // (1e-3 relative for the live and the stored record's last samples).
      QVERIFY2(expanded <= 0.10 * sigma * 1.001, demo.out.constData());
    } else {
      QCOMPARE(analysed, planned);
    }
    // The stand was at least where the programs kept it: three multisines of 70 s + 2 x 5 s
    // ramps + 3 s settling, and the dynamic run's ramp in and whole periods, each with 10 s of
    // pre-roll.
    const double programs = 3 * (10.0 + 83.0) + 10.0 + 10.0 + analysed * 132.0;
    checkStandTime(o, programs, 420.0);
    if (QTest::currentTestFailed()) return;
    // The field replay (420 s of LMG1903) and the three-way comparison (issue 15): the multisine
    // run's sigma is the analysis's; E_n = |a - b| / sqrt(Ua^2 + Ub^2) of the figures given.
    const QJsonObject v = o["validation"].toObject();
    const QJsonObject m = v["multisine"].toObject(), r = v["replay"].toObject();
    QCOMPARE(m["error_rms_deg"].toDouble(), sigma);
    QVERIFY(r["error_rms_deg"].toDouble() > 0 && r["expanded_deg"].toDouble() > 0);
    const double p = v["predicted_error_rms_deg"].toDouble();
    const double pu =
        v["prediction"].toObject()["uncertainty"].toObject()["expanded_deg"].toDouble();
    QVERIFY(p > 0 && pu > 0);
    const double en =
        std::abs(p - r["error_rms_deg"].toDouble()) / std::hypot(pu, r["expanded_deg"].toDouble());
    QVERIFY(std::abs(v["e_n"].toObject()["prediction_replay"].toDouble() - en) < 1e-9);
    // `validate` on the session's two runs says the same.
    const auto val = run(ROLLBENCH_CLI,
                         {"validate", "--session", o["session"].toString(), "--multisine",
                          QString::number(m["run"].toInt()), "--replay",
                          QString::number(r["run"].toInt()), "--json"},
                         nss, 60000);
    QVERIFY2(val.exitCode == 0, val.err.constData());
    const QJsonObject w = QJsonDocument::fromJson(val.out).object();
    QCOMPARE(w["predicted_error_rms_deg"].toDouble(), p);
    QCOMPARE(w["e_n"].toObject()["multisine_replay"].toDouble(),
             v["e_n"].toObject()["multisine_replay"].toDouble());
    // The demo stored it for the protocol; `validate --store` adds the next revision.
    const auto stored = run(ROLLBENCH_CLI,
                            {"validate", "--session", o["session"].toString(), "--multisine",
                             QString::number(m["run"].toInt()), "--replay",
                             QString::number(r["run"].toInt()), "--store", "--actor", "qa"},
                            nss, 60000);
    QVERIFY2(stored.exitCode == 0, stored.err.constData());
    const auto info =
        run(ROLLBENCH_CLI, {"session", "info", o["session"].toString(), "--json"}, nss, 60000);
    QList<int> revisions;
    for (const auto& a : QJsonDocument::fromJson(info.out).object()["analyses"].toArray())
      if (a.toObject()["kind"].toString() == "validation") {
        QCOMPARE(a.toObject()["run"].toInt(), r["run"].toInt());
        revisions << a.toObject()["revision"].toInt();
      }
    QCOMPARE(revisions, (QList<int>{1, 2}));
    // The protocol states the prediction as an opinion (7.8.7) with the figures stored.
    QProcess text;
    text.start("pdftotext", {"-layout", o["protocol"].toString(), "-"});
    QVERIFY(text.waitForFinished(60000));
    const QString pdf = QString::fromUtf8(text.readAllStandardOutput()).simplified();
    QVERIFY2(pdf.contains("8.1 Opinions and interpretations (7.8.7)"), qPrintable(pdf.left(400)));
    QVERIFY(pdf.contains("OPINION AND INTERPRETATION"));
    // Its decision rule is sigma's, not a type-test profile's.
    QVERIFY(pdf.contains("the item conforms when σ + U does not exceed the specified tolerance T"));
    QVERIFY(!pdf.contains("criterion of the profile"));
    QVERIFY2(pdf.contains(QString::number(p, 'f', 4) + "°, U = " + QString::number(pu, 'f', 4)),
             qPrintable(QString::number(p, 'f', 4)));
  }

  // The paper's plan: 12 harmonic runs on its grid and the 15-minute dynamic run.
  void paperPlan() {
    QTemporaryDir dir;
    const QString nss = dir.filePath("nss");
    const auto demo =
        run(ROLLBENCH_CLI, {"demo", "--plan", "paper", "--out", dir.filePath("out"), "--json"}, nss,
            600000);
    QVERIFY2(demo.exitCode == 0, demo.err.constData());
    const QJsonObject o = QJsonDocument::fromJson(demo.out).object();
    QCOMPARE(o["plan"].toString(), QString("paper"));
    checkCommon(o, demo.out, nss);
    if (QTest::currentTestFailed()) return;
    const auto points = o["linearity"].toArray();
    QCOMPARE(points.size(), 12);
    QSet<QString> grid;
    for (const auto& p : points) {
      const auto q = p.toObject();
      grid.insert(
          QString("%1/%2").arg(q["period_s"].toDouble()).arg(q["amplitude_deg"].toDouble()));
    }
    QCOMPARE(grid.size(), 12);  // 3, 5, 7, 10 s x 2, 5, 10 deg
    // Over the 12 runs the white noise (0.05 deg per sample at 50 Hz, 8 cycles) leaves the mean
    // within ~4e-4 (1 sigma): 2e-3 is 5 sigma.
    checkGainMean(points, o, 2e-3);
    if (QTest::currentTestFailed()) return;
    QVERIFY(o["adaptive_stop"].toString().isEmpty());
    // 12 harmonic runs (6 cycles and two ramps of one period each: 8 periods) and 900 s, each
    // with 10 s of pre-roll.
    const double programs = 13 * 10.0 + 2 * 8 * (3 + 5 + 7 + 10) + 8 * (3 + 5 + 7 + 10) + 900.0;
    checkStandTime(o, programs, 420.0);
  }
};

QTEST_GUILESS_MAIN(TestDemo)
#include "tst_demo.moc"
