// rollbench-cli analyze's uncertainty budget and decision rule (issue 11): the JSON contract
// "uncertainty": {"budget": [{"source", "type", "u_deg", "dof"}], "combined_deg", "effective_dof",
// "coverage_factor", "expanded_deg"}, Type B inputs that raise u_c, the clock skew of two
// loggers, and the verdict with its exit code. Records: the real Seapath pair (tests/data).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "cli_run.h"

namespace {

using Run = rb::test::ProcessRun;
using rb::test::cli;

QStringList seapathPair() {
  const QString base = QString(ROLLBENCH_TEST_DATA) + "/field/openrvdas_NBP1406_";
  return {"analyze",
          "--reference",
          base + "seapath330/psxn23_roll_pitch_heading_heave.csv",
          "--device",
          base + "seapath200/psxn23_roll_pitch_heading_heave.csv",
          "--column",
          "roll_deg",
          "--json"};
}

QJsonObject analyze(const QStringList& extra) {
  const auto r = cli(seapathPair() + extra);
  if (r.exitCode != 0) qWarning("%s", r.err.constData());
  return QJsonDocument::fromJson(r.out).object();
}

}  // namespace

class TestCliUncertainty : public QObject {
  Q_OBJECT
 private slots:
  void budgetFollowsTheContract() {
    const QJsonObject u = analyze({})["uncertainty"].toObject();
    for (const char* key :
         {"budget", "combined_deg", "effective_dof", "coverage_factor", "expanded_deg"})
      QVERIFY2(u.contains(key), key);
    double sumSquares = 0.0;
    bool typeA = false;
    for (const auto& v : u["budget"].toArray()) {
      const QJsonObject c = v.toObject();
      for (const char* key : {"source", "type", "u_deg", "dof"}) QVERIFY2(c.contains(key), key);
      QVERIFY(c["type"].toString() == "A" || c["type"].toString() == "B");
      typeA |= c["type"].toString() == "A";
      sumSquares += std::pow(c["u_deg"].toDouble(), 2);
    }
    QVERIFY(typeA);
    QVERIFY(std::fabs(u["combined_deg"].toDouble() - std::sqrt(sumSquares)) < 1e-12);
    QVERIFY(std::fabs(u["expanded_deg"].toDouble() -
                      u["coverage_factor"].toDouble() * u["combined_deg"].toDouble()) < 1e-12);
    // k for 95 % lies between the normal 1.960 and Student's t at 1 degree of freedom.
    QVERIFY(u["coverage_factor"].toDouble() > 1.959 && u["coverage_factor"].toDouble() < 12.71);
    // The units log roll at 0.01 deg: quantisation is found in both records, q / sqrt(12).
    for (const auto& v : u["budget"].toArray())
      if (v.toObject()["source"].toString().startsWith("quantisation"))
        QVERIFY2(std::fabs(v.toObject()["u_deg"].toDouble() - 0.01 / std::sqrt(12.0)) < 1e-9,
                 qPrintable(v.toObject()["source"].toString()));
  }

  // Two units on one ship, always moving: no rest span, so the dynamic bias is the mean error;
  // the total error is sqrt(b^2 + sigma^2).
  void totalErrorCombinesTheBiasAndSigma() {
    const QJsonObject o = analyze({});
    QVERIFY(!o.contains("static_offset"));
    QCOMPARE(o["dynamic_bias_deg"].toDouble(), o["bias_deg"].toDouble());
    QCOMPARE(o["dynamic_bias_uncertainty_deg"].toDouble(), o["bias_uncertainty_deg"].toDouble());
    const double total =
        std::hypot(o["dynamic_bias_deg"].toDouble(), o["error_rms_deg"].toDouble());
    QVERIFY(std::fabs(o["total_error_deg"].toDouble() - total) < 1e-12);
    QVERIFY(o["total_error_uncertainty_deg"].toDouble() > 0.0);
  }

  void typeBInputsRaiseTheCombinedUncertainty() {
    const double base = analyze({})["uncertainty"].toObject()["combined_deg"].toDouble();
    const double withRef = analyze({"--reference-uncertainty", "0.05"})["uncertainty"]
                               .toObject()["combined_deg"]
                               .toDouble();
    const double withTime = analyze({"--time-uncertainty", "0.05"})["uncertainty"]
                                .toObject()["combined_deg"]
                                .toDouble();
    QVERIFY2(withRef > base && withTime > base,
             qPrintable(QString("%1 %2 %3").arg(base).arg(withRef).arg(withTime)));
    // Independent inputs add in quadrature: the reference's 0.05 deg exactly.
    QVERIFY(std::fabs(withRef * withRef - base * base - 0.0025) < 1e-9);
  }

  void verdictFollowsTheDecisionRule() {
    const QJsonObject o = analyze({});
    const double sigma = o["error_rms_deg"].toDouble();
    const double u = o["uncertainty"].toObject()["expanded_deg"].toDouble();
    auto verdict = [&](double tolerance, const char* rule) {
      const auto r =
          cli(seapathPair() + QStringList{"--tolerance", QString::number(tolerance, 'g', 12),
                                          "--decision-rule", rule});
      return std::make_pair(
          r.exitCode,
          QJsonDocument::fromJson(r.out).object()["decision"].toObject()["verdict"].toString());
    };
    QCOMPARE(verdict(sigma + 1.01 * u, "guarded"), std::make_pair(0, QString("pass")));
    QCOMPARE(verdict(sigma + 0.5 * u, "guarded"), std::make_pair(0, QString("no statement")));
    QCOMPARE(verdict(sigma - 1.01 * u, "guarded"), std::make_pair(1, QString("fail")));
    QCOMPARE(verdict(sigma + 0.5 * u, "simple"), std::make_pair(0, QString("pass")));
    QCOMPARE(verdict(sigma - 0.5 * u, "simple"), std::make_pair(1, QString("fail")));
    QCOMPARE(
        cli(seapathPair() + QStringList{"--tolerance", "1", "--decision-rule", "lenient"}).exitCode,
        2);
  }

  void clockSkewIsReported() {
    const QJsonObject s = analyze({})["clock_skew"].toObject();
    QVERIFY(s["estimated"].toBool());
    QVERIFY(s.contains("skew_ppm") && s.contains("standard_error_ppm"));
    QVERIFY(!s["corrected"].toBool());
    QVERIFY(analyze({"--skew"})["clock_skew"].toObject()["corrected"].toBool());
  }
};

QTEST_GUILESS_MAIN(TestCliUncertainty)
#include "tst_cli_uncertainty.moc"
