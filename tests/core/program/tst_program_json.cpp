// The program file and the linearity JSON: round trips, the contract keys, and clear refusals.
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include "dsp/error.h"
#include "json/linearity_json.h"
#include "json/program_json.h"
#include "program/program_eval.h"
#include "test_targets.h"

using namespace rb;
using namespace rb::program;

namespace {

StandProgram multisine() {
  SynthesisOptions o;
  o.harmonics = 12;
  o.duration_s = 300.0;
  StandLimits limits;
  limits.maxRate_dps = 3.0;
  return synthesizeProgram(testing::jonswapRoll(), limits, o).program;
}

QString writeText(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
  f.write(text);
  return path;
}

}  // namespace

class TestProgramJson : public QObject {
  Q_OBJECT
 private slots:
  void multisineRoundTrip() {
    const QTemporaryDir dir;
    const StandProgram p = multisine();
    QVERIFY(p.fidelity.scaled);  // carries a warning through the file
    const QString path = dir.filePath("prog.json");
    json::saveProgramFile(p, path);
    const StandProgram q = json::loadProgramFile(path);
    QCOMPARE(q.harmonics.size(), p.harmonics.size());
    for (std::size_t k = 0; k < p.harmonics.size(); ++k) {
      QCOMPARE(q.harmonics[k].frequency_hz,
               p.harmonics[k].frequency_hz);  // shortest round-trip digits
      QCOMPARE(q.harmonics[k].amplitude_deg, p.harmonics[k].amplitude_deg);
      QCOMPARE(q.harmonics[k].phase_rad, p.harmonics[k].phase_rad);
    }
    QCOMPARE(q.duration_s, p.duration_s);
    QCOMPARE(q.ramp_s, p.ramp_s);
    QCOMPARE(q.limits.maxRate_dps, 3.0);
    QCOMPARE(q.fidelity.warnings, p.fidelity.warnings);
    QCOMPARE(q.fidelity.crestFactor, p.fidelity.crestFactor);
    QCOMPARE(evaluate(q, 123.4).angle_deg, evaluate(p, 123.4).angle_deg);
    QCOMPARE(q.phases.method, p.phases.method);
    QCOMPARE(q.phases.seed, p.phases.seed);
  }

  void phasesAndSeedRoundTrip() {
    StandProgram p = multisine();
    p.phases = {"random", std::uint64_t{9007199254740991}};  // 2^53 - 1: exact in a double
    const StandProgram q = json::programFromJson(json::programToJson(p));
    QCOMPARE(q.phases.method, std::string("random"));
    QCOMPARE(q.phases.seed.value_or(0), std::uint64_t{9007199254740991});
    QJsonObject j = json::programToJson(p);
    QJsonObject phases = j["phases"].toObject();
    phases["seed"] = 1.5;
    j["phases"] = phases;
    QVERIFY_THROWS_EXCEPTION(rb::Error, json::programFromJson(j, "p.json"));
    j.remove("phases");  // files written before the phases were recorded
    QVERIFY(json::programFromJson(j).phases.method.empty());
  }

  void waveformRoundTrip() {
    StandProgram p;
    p.waveform = Waveform{10.0, {0.0, 0.1, 0.2, 0.1, 0.0, -0.1}};
    p.duration_s = 0.5;
    p.ramp_s = 0.1;
    const StandProgram q = json::programFromJson(json::programToJson(p));
    QVERIFY(q.waveform && q.harmonics.empty());
    QCOMPARE(q.waveform->angle_deg, p.waveform->angle_deg);
  }

  void programKeys() {
    const QJsonObject o = json::programToJson(multisine());
    for (const char* key :
         {"format", "version", "duration_s", "ramp_s", "limits", "fidelity", "harmonics"})
      QVERIFY2(o.contains(key), key);
    const QJsonObject h = o["harmonics"].toArray().first().toObject();
    for (const char* key : {"frequency_hz", "amplitude_deg", "phase_rad"})
      QVERIFY2(h.contains(key), key);
    const QJsonObject f = o["fidelity"].toObject();
    for (const char* key : {"band_error_db_max", "crest_factor", "peak_angle_deg", "peak_rate_dps",
                            "peak_acc_dps2", "scaled", "warnings"})
      QVERIFY2(f.contains(key), key);
  }

  void badFilesNameTheFileAndField_data() {
    QTest::addColumn<QString>("edit");
    QTest::addColumn<QString>("message");
    QTest::newRow("not JSON") << "garbage"
                              << "not JSON";
    QTest::newRow("negative frequency") << "frequency"
                                        << "harmonics[2].frequency_hz: must be positive";
    QTest::newRow("missing limits") << "limits"
                                    << "limits: missing";
    QTest::newRow("wrong format") << "format"
                                  << "format: must be";
    QTest::newRow("exceeds its limits") << "amplitude"
                                        << "exceeds its own limits";
    QTest::newRow("both harmonics and waveform") << "both"
                                                 << "either harmonics or a waveform";
  }
  void badFilesNameTheFileAndField() {
    QFETCH(QString, edit);
    QFETCH(QString, message);
    QJsonObject o = json::programToJson(multisine());
    QJsonArray h = o["harmonics"].toArray();
    QJsonObject h2 = h[2].toObject();
    if (edit == "frequency") h2["frequency_hz"] = -0.1;
    if (edit == "amplitude") h2["amplitude_deg"] = 50.0;
    h[2] = h2;
    o["harmonics"] = h;
    if (edit == "limits") o.remove("limits");
    if (edit == "format") o["format"] = "something-else";
    if (edit == "both")
      o["waveform"] = QJsonObject{{"rate_hz", 1.0}, {"angle_deg", QJsonArray{0.0, 1.0}}};
    const QTemporaryDir dir;
    const QByteArray text =
        edit == "garbage" ? QByteArray("{ not json") : QJsonDocument(o).toJson();
    const QString path = writeText(dir, "bad.json", text);
    try {
      json::loadProgramFile(path);
      QFAIL("expected an error");
    } catch (const Error& e) {
      QVERIFY2(QString(e.what()).contains(path), e.what());
      QVERIFY2(QString(e.what()).contains(message), e.what());
    }
  }

  void missingFileIsAnError() {
    QVERIFY_THROWS_EXCEPTION(Error, json::loadProgramFile("/nonexistent/prog.json"));
  }

  void linearityTableContract() {
    // a: |K - 1| + 2 u = 0.009 within 0.01, a pass; c: |K - 1| = 0.008 passes simply, but
    // |K - 1| + 2 u = 0.012: no statement; b fails.
    LinearityPoint a{3.0, 2.0, 0.995, -1.5, 0.01, 0.002, 2.0, 1.99, true, 0.002, 0.1, 48.0};
    LinearityPoint b{10.0, 10.0, 0.97, -0.5, 0.02, 0.001, 10.0, 9.7, false};
    LinearityPoint c{5.0, 5.0, 1.008, -1.0, 0.01, 0.001, 5.0, 5.04, true, 0.002, 0.1, 48.0};
    const LinearityTable t = makeLinearityTable({a, b, c}, 0.01);
    QCOMPARE(t.points[0].decision, dsp::Decision::Pass);
    QCOMPARE(t.points[1].decision, dsp::Decision::Fail);
    QCOMPARE(t.points[2].decision, dsp::Decision::NoStatement);
    QVERIFY(t.points[2].pass);
    QCOMPARE(t.decision, dsp::Decision::Fail);
    QCOMPARE(makeLinearityTable({a, c}, 0.01).decision, dsp::Decision::NoStatement);
    QCOMPARE(makeLinearityTable({a}, 0.01).decision, dsp::Decision::Pass);
    const QJsonObject o = json::linearityTableToJson(t);
    // The shape the protocol and GUI helpers rely on.
    for (const char* key : {"tolerance", "points", "gain_mean", "gain_std", "pass", "decision"})
      QVERIFY2(o.contains(key), key);
    const QJsonObject p = o["points"].toArray().first().toObject();
    for (const char* key : {"period_s", "amplitude_deg", "gain", "phase_deg", "residual_deg", "thd",
                            "pass", "u_gain", "u_phase_deg", "u_dof", "decision"})
      QVERIFY2(p.contains(key), key);
    QCOMPARE(p["u_gain"].toDouble(), 0.002);
    QCOMPARE(p["u_phase_deg"].toDouble(), 0.1);
    QCOMPARE(o["points"].toArray()[2].toObject()["decision"].toString(), QString("no statement"));
    QCOMPARE(o["tolerance"].toDouble(), 0.01);
    QCOMPARE(o["pass"].toBool(), false);
    const LinearityTable back = json::linearityTableFromJson(o);
    QCOMPARE(back.points.size(), std::size_t(3));
    QCOMPARE(back.points[1].gain, 0.97);
    QCOMPARE(back.points[0].uGain, 0.002);
    QCOMPARE(back.points[0].uPhase_deg, 0.1);
    QCOMPARE(back.points[2].decision, dsp::Decision::NoStatement);
    QCOMPARE(back.gainMean, t.gainMean);
    QCOMPARE(back.pass, false);
    // A table stored before the uncertainties loads with u = 0 (not known): simple acceptance.
    QJsonObject old = o;
    QJsonArray oldPoints;
    for (const auto& v : o["points"].toArray()) {
      QJsonObject q = v.toObject();
      for (const char* key : {"u_gain", "u_phase_deg", "u_dof", "decision"}) q.remove(key);
      oldPoints.append(q);
    }
    old["points"] = oldPoints;
    old.remove("decision");
    const LinearityTable legacy = json::linearityTableFromJson(old);
    QCOMPARE(legacy.points[2].uGain, 0.0);
    QCOMPARE(legacy.points[2].decision, dsp::Decision::Pass);
    QCOMPARE(legacy.decision, dsp::Decision::Fail);
    QJsonObject broken = o;
    broken.remove("gain_std");
    QVERIFY_THROWS_EXCEPTION(Error, json::linearityTableFromJson(broken));
  }
};

QTEST_APPLESS_MAIN(TestProgramJson)
#include "tst_program_json.moc"
