// rollbench-cli demo --profile imo-msc363 on the emulator, with the three simulated
// inclinometers, then `profile imo-msc363` on the session it left. The presets' errors decide:
//  - paper-inclinometer: every criterion passes with a margin;
//  - hrm-period-3pct (3 % period bias): 0.03 P against max(0.05 P, 1 s): every reading passes,
//    the regular roll's and the irregular roll's (periods up to ~28 s);
//  - hrm-amplitude-15pct: the error 0.15 x 0.996 A crosses the 1 deg limit at A = 6.7 deg:
//    each regular-roll reading fails above 8 deg and passes below 6 deg (irregular: above 9 and
//    below 4.5 deg; between, U decides or withholds).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <vector>

#include "cli_run.h"

namespace {

using Run = rb::test::ProcessRun;

Run run(const QStringList& args, const QString& nssDir, int timeout_ms) {
  return rb::test::cli(args, rb::test::environmentWithNss(nssDir), timeout_ms);
}

QJsonObject criterion(const QJsonObject& o, const QString& name) {
  for (const auto& c : o["criteria"].toArray())
    if (c.toObject()["name"].toString() == name) return c.toObject();
  return {};
}

}  // namespace

class TestDemoImo : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QVERIFY(nss_.isValid() && out_.isValid()); }
  void paperInclinometerPassesWithMargins();
  void periodBiasPasses();
  void amplitudeScaleFailsAboveSevenDegrees();

 private:
  QJsonObject demo(const QString& preset, const QByteArray& tag, int speed);
  QTemporaryDir nss_, out_;
};

// At 10x or 20x, not the demo's 40x: the reports take the host's arrival stamps, and on a loaded
// machine a 25 ms stall is a second of device time at 40x, enough to line a report up with the
// wrong cycle (the alignment guard is 0.25 s; a lab's instrument runs at 1x). The two presets
// whose margins are asserted run at 10x: at 20x and a load of 7-9 (three builds beside) one
// regular-roll period reading came within U of its limit.
QJsonObject TestDemoImo::demo(const QString& preset, const QByteArray& tag, int speed) {
  const auto r = run({"demo", "--profile", "imo-msc363", "--preset", preset, "--speed",
                      QString::number(speed), "--out", out_.filePath(tag), "--json"},
                     nss_.path(), 600000);
  if (r.exitCode != 0) qWarning("%s", r.err.constData());
  QJsonParseError e;
  const auto doc = QJsonDocument::fromJson(r.out, &e);
  if (e.error != QJsonParseError::NoError) qWarning("%s %s", r.out.constData(), r.err.constData());
  auto o = doc.object();
  o["exit"] = r.exitCode;
  return o;
}

void TestDemoImo::paperInclinometerPassesWithMargins() {
  const auto o = demo("paper-inclinometer", "paper", 10);
  QCOMPARE(o["exit"].toInt(), 0);
  QCOMPARE(o["criteria"].toArray().size(), 4);
  QCOMPARE(o["verdict"].toString(), QString("pass"));  // the protocol's: the criteria's
  for (const auto& v : o["criteria"].toArray()) {
    const auto c = v.toObject();
    QVERIFY2(c["pass"].toBool(), qPrintable(c["name"].toString()));
    QVERIFY2(c["readings"].toInt() >= 30, qPrintable(c["name"].toString()));
    // Every reading passes with its U (guarded acceptance). The margins: angles, the largest
    // error at most 65 % of its limit (gain 0.996, 0.01 deg steps, 0.1 deg reports); periods,
    // whose maxima both the instrument and the reference place by fitting the crest (0.1 s
    // reports), the largest at most 40 % of its limit and the RMS error under 0.1 s (seen:
    // 0.11 s and 0.03 s).
    const bool period = c["name"].toString() == "roll_period";
    QVERIFY2(c["measured"].toDouble() < (period ? 0.4 : 0.65) * c["limit"].toDouble(),
             qPrintable(QJsonDocument(c).toJson()));
    if (period) QVERIFY2(c["rms_error"].toDouble() < 0.1, qPrintable(QJsonDocument(c).toJson()));
    for (const char* key : {"measured", "limit", "expanded_uncertainty"})
      QVERIFY(c[key].toDouble() >= 0 && std::isfinite(c[key].toDouble()));
  }
  // sigma beside them: mostly the paper preset's 0.2 s latency times the roll rate, at the
  // profile's 5 deg RMS irregular roll (~15 s periods, about 2.5 deg/s RMS): 0.4-0.8 deg.
  const double sigma = o["dynamic_error"].toObject()["sigma_deg"].toDouble();
  QVERIFY2(sigma > 0.4 && sigma < 0.8, qPrintable(QString::number(sigma)));
  // The same criteria from the recorded session.
  const auto r = run({"profile", "imo-msc363", "--session", o["session"].toString(), "--json"},
                     nss_.path(), 120000);
  QCOMPARE(r.exitCode, 0);
  const auto again = QJsonDocument::fromJson(r.out).object();
  for (const auto& name :
       {"heel_angle", "roll_period", "roll_amplitude_port", "roll_amplitude_starboard"})
    QCOMPARE(criterion(again, name)["measured"].toDouble(),
             criterion(o, name)["measured"].toDouble());
  QVERIFY(QFileInfo(o["protocol"].toString()).size() > 10000);
}

// 0.03 P against max(0.05 P, 1 s): regular roll 0.36 s at most (12 s), irregular roll (5 deg
// RMS, periods up to ~28 s) 2 % of P under its limit. Both the instrument and the reference place
// a maximum by fitting its crest (roll_cycles.h), so the instrument's noise moves it by a few
// hundredths of a second (irregular roll: 0.03 s RMS, 0.06 s at most, besides the 3 %): every
// reading passes, the criterion passes, and the bias shows in both parts.
void TestDemoImo::periodBiasPasses() {
  const auto o = demo("hrm-period-3pct", "period", 10);
  QCOMPARE(o["exit"].toInt(), 0);
  const auto c = criterion(o, "roll_period");
  QVERIFY2(c["pass"].toBool(), qPrintable(QJsonDocument(c).toJson()));
  for (const char* part : {"regular roll", "irregular roll"}) {
    int n = 0;
    double bias = 0, squares = 0;
    std::vector<double> timing;
    for (const auto& v : c["reading_list"].toArray()) {
      const auto r = v.toObject();
      if (r["part"].toString() != part) continue;
      ++n;
      QVERIFY2(r["decision"].toString() == "pass", qPrintable(QJsonDocument(r).toJson()));
      bias += r["error"].toDouble() / r["reference"].toDouble();
      // Beside the bias, the instrument's timing: its reports rounded to 0.1 s (0.03 s RMS), the
      // ramp cycles' moving maxima, and the host's stamps at 10x, where one stall of the shared
      // machine moves one reading (0.23 s seen at a load of 7, 0.37 s at 5 beside a build).
      const double t = std::fabs(r["error"].toDouble() - 0.03 * r["reference"].toDouble());
      timing.push_back(t);
      squares += t * t;
    }
    QVERIFY2(n >= (part == QLatin1String("regular roll") ? 300 : 100), part);
    // The bias shows: the mean relative error is 3 % (+-0.5 %).
    QVERIFY2(std::fabs(bias / n - 0.03) < 0.005, qPrintable(QString::number(bias / n)));
    // Before the crest fit single readings were off by up to 0.5 s; now the RMS stays under
    // 0.1 s and all but 1 % of the readings under 0.35 s, whatever a stall does to one of them.
    std::sort(timing.begin(), timing.end());
    const double rms = std::sqrt(squares / n);
    const double p99 = timing[static_cast<std::size_t>(0.99 * (timing.size() - 1))];
    qInfo("%s: timing besides the bias: RMS %.3f s, 99th percentile %.3f s, worst %.3f s", part,
          rms, p99, timing.back());
    QVERIFY2(rms < 0.1, qPrintable(QString("%1: RMS %2 s").arg(part).arg(rms)));
    QVERIFY2(p99 < 0.35, qPrintable(QString("%1: 99th percentile %2 s").arg(part).arg(p99)));
  }
}

void TestDemoImo::amplitudeScaleFailsAboveSevenDegrees() {
  const auto o = demo("hrm-amplitude-15pct", "amplitude", 20);
  QCOMPARE(o["exit"].toInt(), 0);
  for (const char* name : {"roll_amplitude_port", "roll_amplitude_starboard"}) {
    const auto c = criterion(o, name);
    QVERIFY2(!c["pass"].toBool(), name);
    QCOMPARE(c["decision"].toString(), QString("fail"));
    int above = 0, below = 0;
    for (const auto& v : c["reading_list"].toArray()) {
      const auto r = v.toObject();
      const double a = r["reference"].toDouble();
      // Irregular maxima carry the instrument's own error (up to ~0.2 deg with the paper
      // preset) beside the 15 %: there the bands keep that far from the 6.7 deg crossing.
      const bool irregular = r["part"].toString() == "irregular roll";
      if (a > (irregular ? 9.0 : 8.0)) {
        ++above;
        QVERIFY2(r["decision"].toString() == "fail", qPrintable(QJsonDocument(r).toJson()));
      } else if (a < (irregular ? 4.5 : 6.0)) {
        ++below;
        QVERIFY2(r["decision"].toString() == "pass", qPrintable(QJsonDocument(r).toJson()));
      }
    }
    QVERIFY(above >= 20 && below >= 20);
  }
  QVERIFY(criterion(o, "roll_period")["pass"].toBool());
  QVERIFY(criterion(o, "heel_angle")["pass"].toBool());
  QCOMPARE(o["verdict"].toString(), QString("fail"));
}

QTEST_GUILESS_MAIN(TestDemoImo)
#include "tst_demo_imo.moc"
