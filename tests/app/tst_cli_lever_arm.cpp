// The lever arms stored with a session (issue 15): `session info` lists them, the protocol prints
// them ("on the stand X m, on the ship Y m" or "not given"), and `predict --session` uses them
// when --stand-lever-arm/--ship-lever-arm are not given: the same JSON numbers as the options.
// Old sessions (no lever arm keys) read as "not given". Run as a user runs the CLI (QProcess).
#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_run.h"
#include "program/roll_response.h"
#include "sample_sessions.h"
#include "session/session_prediction.h"

namespace {

using Run = rb::test::ProcessRun;
using rb::test::cli;

QJsonObject json(const QStringList& args) {
  const Run r = cli(args + QStringList{"--json"});
  if (r.exitCode != 0) qWarning("%s", r.err.constData());
  return QJsonDocument::fromJson(r.out).object();
}

QString pdfText(const QString& pdf) {
  QProcess text;
  text.start("pdftotext", {"-layout", pdf, "-"});
  text.waitForFinished(60000);
  return QString::fromUtf8(text.readAllStandardOutput()).simplified();
}

// A JONSWAP sea with the ship's roll: power at periods the stand's two tones (9 s, 5 s) bracket.
const QStringList kSea{"--model",       "jonswap", "--hs",           "3",  "--tp", "9",
                       "--roll-period", "7",       "--roll-damping", "0.1"};

}  // namespace

class TestCliLeverArm : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString withArms_, without_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    withArms_ = rb::test::writeSampleSession(dir_.filePath("arms.rbsession"), {}, 0.5, 12.0);
    without_ = rb::test::writeSampleSession(dir_.filePath("old.rbsession"), {});
  }

  void storedAndReadBack() {
    const auto m = rb::session::SessionReader(withArms_).metadata();
    QCOMPARE(*m.standLeverArm_m, 0.5);
    QCOMPARE(*m.shipLeverArm_m, 12.0);
    const auto old = rb::session::SessionReader(without_).metadata();
    QVERIFY(!old.standLeverArm_m && !old.shipLeverArm_m);
  }

  void sessionInfoListsThem() {
    const QJsonObject arm = json({"session", "info", withArms_})["lever_arm"].toObject();
    QCOMPARE(arm["stand_m"].toDouble(), 0.5);
    QCOMPARE(arm["ship_m"].toDouble(), 12.0);
    QVERIFY(json({"session", "info", without_})["lever_arm"].toObject()["stand_m"].isNull());
    const Run text = cli({"session", "info", withArms_});
    QVERIFY2(text.out.contains("Lever arm  on the stand 0.5 m, on the ship 12 m"),
             text.out.constData());
    QVERIFY(cli({"session", "info", without_})
                .out.contains("Lever arm  on the stand not given, on the ship not given"));
  }

  void predictTakesTheSessionsLeverArms() {
    const QJsonObject fromSession = json(QStringList{"predict", "--session", withArms_} + kSea);
    const QJsonObject fromOptions =
        json(QStringList{"predict", "--session", without_, "--stand-lever-arm", "0.5",
                         "--ship-lever-arm", "12"} +
             kSea);
    const QJsonObject none = json(QStringList{"predict", "--session", without_} + kSea);
    QCOMPARE(fromSession["lever_arm"].toObject()["from"].toString(), QString("session"));
    QVERIFY(fromSession["lever_arm"].toObject()["applied"].toBool());
    QCOMPARE(fromOptions["lever_arm"].toObject()["from"].toString(), QString("options"));
    QVERIFY(!none["lever_arm"].toObject()["applied"].toBool());
    qInfo("predicted sigma: session's lever arms %.5f deg, the same as options %.5f, none %.5f",
          fromSession["predicted_error_rms_deg"].toDouble(),
          fromOptions["predicted_error_rms_deg"].toDouble(),
          none["predicted_error_rms_deg"].toDouble());
    // The two sessions hold the same run (same seed): the numbers are the same bit for bit.
    for (const char* key :
         {"predicted_error_rms_deg", "motion_deg", "noise_deg", "uncovered_share", "roll_rms_deg"})
      QCOMPARE(fromSession[key].toDouble(), fromOptions[key].toDouble());
    QCOMPARE(fromSession["uncertainty"].toObject()["expanded_deg"].toDouble(),
             fromOptions["uncertainty"].toObject()["expanded_deg"].toDouble());
    // 12 m above the axis reads phi - r phi''/g: more error than the stand's mounting shows.
    QVERIFY2(fromSession["predicted_error_rms_deg"].toDouble() >
                 none["predicted_error_rms_deg"].toDouble() * 1.05,
             qPrintable(QString("%1 vs %2")
                            .arg(fromSession["predicted_error_rms_deg"].toDouble())
                            .arg(none["predicted_error_rms_deg"].toDouble())));
    // Options override the session's.
    const QJsonObject overridden =
        json(QStringList{"predict", "--session", withArms_, "--stand-lever-arm", "0",
                         "--ship-lever-arm", "0"} +
             kSea);
    QCOMPARE(overridden["predicted_error_rms_deg"].toDouble(),
             none["predicted_error_rms_deg"].toDouble());
  }

  void protocolPrintsThem() {
    const QString pdf = dir_.filePath("arms.pdf"), oldPdf = dir_.filePath("old.pdf");
    QCOMPARE(cli({"protocol", withArms_, "--out", pdf}).exitCode, 0);
    QCOMPARE(cli({"protocol", without_, "--out", oldPdf}).exitCode, 0);
    const QString text = pdfText(pdf);
    // The label wraps in its column: its first words, then the value.
    QVERIFY2(
        text.contains("Lever arm (the item's height above on the stand 0.5 m, on the ship 12 m"),
        qPrintable(text.mid(text.indexOf("Lever") - 200, 600)));
    QVERIFY(pdfText(oldPdf).contains("on the stand not given, on the ship not given"));
    QVERIFY(!text.contains("8.1 Opinions"));  // no prediction stored yet
  }

  // A prediction stored as the results page stores it: the protocol's 8.1 shows its figures.
  void protocolShowsTheStoredPrediction() {
    rb::program::SeaState sea;
    sea.significantHeight_m = 3.0;
    sea.peakPeriod_s = 9.0;
    rb::session::Condition c;
    c.kind = "model";
    c.source = "JONSWAP Hs 3 m Tp 9 s, roll period 7 s";
    c.spectrum.psd =
        rb::program::rollSpectrum(rb::program::SeaSpectrum(sea), {7.0, 0.1, 1.0}, 1.0, 0.0005);
    auto p = rb::session::predictForSession(withArms_, std::nullopt, c);
    rb::session::setFieldTrial(p, 0.2);
    rb::session::storePrediction(withArms_, p, "A. Operator");
    // The same numbers as the CLI's for the same condition and lever arms.
    const QJsonObject cli = json(QStringList{"predict", "--session", withArms_} + kSea);
    QCOMPARE(p.report.prediction.predictedRms_deg, cli["predicted_error_rms_deg"].toDouble());
    const QString pdf = dir_.filePath("prediction.pdf");
    QCOMPARE(::cli({"protocol", withArms_, "--out", pdf}).exitCode, 0);
    const QString text = pdfText(pdf);
    QVERIFY(text.contains("8.1 Opinions and interpretations (7.8.7)"));
    const auto& r = p.report.prediction;
    const QString predicted = QString::number(r.predictedRms_deg, 'f', 4) +
                              "°, U = " + QString::number(r.uncertainty.expanded_deg, 'f', 4) + "°";
    QVERIFY2(text.contains(predicted),
             qPrintable(predicted + " | " + text.mid(text.indexOf("8.1 Opinions"), 1500)));
    QVERIFY(text.contains("H moved from the stand's lever arm to the ship's"));
    QVERIFY(text.contains("0.2000°, U not given"));
  }
};

QTEST_GUILESS_MAIN(TestCliLeverArm)
#include "tst_cli_lever_arm.moc"
