// The lever arms stored with a session (issue 15): `session info` lists them, the protocol prints
// them ("on the stand X m, on the ship Y m" or "not given"), and `predict --session` uses them
// when --stand-lever-arm/--ship-lever-arm are not given: the same JSON numbers as the options.
// Old sessions (no lever arm keys) read as "not given". Run as a user runs the CLI (QProcess).
#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "sample_sessions.h"

namespace {

struct Run {
  int exitCode;
  QByteArray out, err;
};

Run cli(const QStringList& args) {
  QProcess p;
  p.start(ROLLBENCH_CLI, args);
  p.waitForFinished(120000);
  return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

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
const QStringList kSea{"--model", "jonswap", "--hs",          "3",  "--tp",
                       "9",       "--roll-period", "7", "--roll-damping", "0.1"};

}  // namespace

class TestCliLeverArm : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString withArms_, without_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    rb::test::SampleSession s;
    s.standLeverArm_m = 0.5;
    s.shipLeverArm_m = 12.0;
    withArms_ = rb::test::writeSampleSession(dir_.filePath("arms.rbsession"), s);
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
    // The two sessions hold the same run (same seed): the numbers are the same bit for bit.
    for (const char* key : {"predicted_error_rms_deg", "motion_deg", "noise_deg",
                            "uncovered_share", "roll_rms_deg"})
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
    QVERIFY2(text.contains("Lever arm (the item's height above the roll axis) on the stand "
                           "0.5 m, on the ship 12 m"),
             qPrintable(text.left(3000)));
    QVERIFY(pdfText(oldPdf).contains("on the stand not given, on the ship not given"));
  }
};

QTEST_GUILESS_MAIN(TestCliLeverArm)
#include "tst_cli_lever_arm.moc"
