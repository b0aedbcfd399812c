// Round trip, re-analysis with revisions, reproduction to 1e-12, comparison, import of the real
// NBP1406 Seapath pair.
#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <numbers>
#include <random>

#include "dsp/record_analysis.h"
#include "io/csv_reader.h"
#include "session/session_import.h"
#include "session/session_reader.h"
#include "session/session_review.h"
#include "session/sql_util.h"
#include "session_fixture.h"
#include "test_data.h"
#include "version/version.h"

using namespace rb::session;

class SessionStoreTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  QString record(const QString& name, const testing::Recording& rec, int blockSize);

 private slots:
  void roundTripIsExact_data();
  void roundTripIsExact();
  void metadataRoundTrip();
  void reanalysisKeepsOriginal();
  void storesTheResultAsCompactText();
  void readsAnalysesWithoutTheirResult();
  void reproductionTo1e12();
  void comparesSerialNumbers();
  void importsRealSeapathPair();
  void refusesMisuse();
  void analysesTheSteadyPartOnly();
  void restAndReproductionEnterTheAnalysis();
};

QString SessionStoreTest::record(const QString& name, const testing::Recording& rec,
                                 int blockSize) {
  const QString path = dir_.filePath(name);
  auto w = SessionWriter::create(path, testing::exampleMetadata());
  const StreamId ref = w->addStream({"stand", StreamRole::Reference, "deg", "sim stand", 50});
  const StreamId dev = w->addStream({"sensor", StreamRole::Device, "deg", "sim TSS1", 50});
  const RunId run = w->beginRun(RunKind::Dynamic, "dynamic", QJsonObject{{"duration_s", 60}},
                                rec.reference.time_s.front());
  const auto n = rec.reference.size();
  for (std::size_t i = 0; i < n; i += blockSize) {
    const std::size_t m = std::min<std::size_t>(blockSize, n - i);
    w->append(ref, std::span(rec.reference.time_s).subspan(i, m),
              std::span(rec.reference.value).subspan(i, m));
    w->append(dev, std::span(rec.device.time_s).subspan(i, m),
              std::span(rec.device.value).subspan(i, m));
  }
  w->endRun(run, RunStatus::Completed, rec.device.time_s.back());
  w->close();
  if (w->failed()) qFatal("%s", qPrintable(w->failure()));
  reanalyze(path, run, {}, "A. Operator", "initial analysis");
  return path;
}

void SessionStoreTest::roundTripIsExact_data() {
  QTest::addColumn<int>("blockSize");
  QTest::newRow("sample by sample") << 1;
  QTest::newRow("blocks of 17") << 17;
  QTest::newRow("one block larger than a chunk") << 100000;
}

void SessionStoreTest::roundTripIsExact() {
  QFETCH(int, blockSize);
  const auto rec = testing::makeRecording(120, 50, 0.1, 7);
  const QString path = record(QStringLiteral("rt-%1.rbsession").arg(blockSize), rec, blockSize);
  const SessionReader reader(path);
  QVERIFY2(reader.openReport().ok(), "a fresh session must open without issues");
  const IntegrityReport full = reader.verify();
  QVERIFY(full.ok());
  QVERIFY(full.sealed && full.sealMatches && full.sqliteOk && full.auditChainOk);
  QCOMPARE(full.chunksValid, full.chunksTotal);
  const auto ref = reader.readStream(reader.stream("stand")->id);
  const auto dev = reader.readStream(reader.stream("sensor")->id);
  // Exact: every double back bit for bit (QCOMPARE on vectors of double compares with ==).
  QCOMPARE(ref.time_s, rec.reference.time_s);
  QCOMPARE(ref.value, rec.reference.value);
  QCOMPARE(dev.time_s, rec.device.time_s);
  QCOMPARE(dev.value, rec.device.value);
  const auto runs = reader.runs();
  QCOMPARE(runs.size(), std::size_t(1));
  QCOMPARE(runs[0].status, RunStatus::Completed);
  QCOMPARE(runs[0].program["duration_s"].toInt(), 60);
  QCOMPARE(reader.stream("stand")->samples, qint64(rec.reference.size()));
}

void SessionStoreTest::metadataRoundTrip() {
  const auto rec = testing::makeRecording(20, 20, 0.1, 1);
  const SessionReader reader(record("meta.rbsession", rec, 10));
  const SessionMetadata m = reader.metadata(), e = testing::exampleMetadata();
  QCOMPARE(m.device.serial, e.device.serial);
  QCOMPARE(m.device.type, e.device.type);
  QCOMPARE(*m.device.tolerance_deg, *e.device.tolerance_deg);
  QCOMPARE(m.device.workingBand->high_hz, e.device.workingBand->high_hz);
  QCOMPARE(m.customer.address, e.customer.address);
  QCOMPARE(m.lab.name, e.lab.name);
  QCOMPARE(m.stand.calibrationCertificate, e.stand.calibrationCertificate);
  QCOMPARE(m.stand.encoderUncertainty_deg, e.stand.encoderUncertainty_deg);
  QCOMPARE(*m.environment.temperature_c, 21.5);
  QVERIFY(!m.environment.pressure_hpa);
  QCOMPARE(m.extra.value("order"), QStringLiteral("PO-77"));
  QCOMPARE(m.softwareVersion, QString::fromLatin1(rb::kVersion));
  QVERIFY(!m.sessionId.isEmpty() && !m.createdUtc.isEmpty());
}

void SessionStoreTest::reanalysisKeepsOriginal() {
  const auto rec = testing::makeRecording(120, 20, 0.1, 3);
  const QString path = record("reanalysis.rbsession", rec, 20);
  const qint64 run = SessionReader(path).runs().front().id;
  const AnalysisRecord original = *SessionReader(path).latestAnalysis(run, "dynamic");
  DynamicParameters p = parametersFromJson(original.parameters);
  p.analysis.window = rb::dsp::LagWindow::Parzen;
  const AnalysisRecord second = reanalyze(path, run, p, "QA: B. Reviewer", "Parzen window check");
  QCOMPARE(second.revision, 2);
  QCOMPARE(*second.parentId, original.id);
  QCOMPARE(second.result["window"].toString(), QStringLiteral("parzen"));
  const SessionReader reader(path);
  QCOMPARE(reader.analyses().size(), std::size_t(2));
  QCOMPARE(reader.analysis(original.id)->result, original.result);  // kept unchanged
  QVERIFY(reader.verify().ok());
  const auto audit = reader.audit();
  QCOMPARE(audit.back().action, QStringLiteral("session.close"));
  QCOMPARE(audit.back().actor, QStringLiteral("QA: B. Reviewer"));
}

// The result is bound as UTF-8 bytes cast to TEXT (no UTF-16 copy): the column must still be
// TEXT holding exactly QJsonDocument's compact text (what a QString binding stored), its SHA-256
// the stored one, and a non-ASCII reason and result string must survive.
void SessionStoreTest::storesTheResultAsCompactText() {
  const auto rec = testing::makeRecording(60, 20, 0.1, 5);
  const QString path = record("text.rbsession", rec, 20);
  const qint64 run = SessionReader(path).runs().front().id;
  NewAnalysis a;
  a.runId = run;
  a.kind = QStringLiteral("note");
  a.reason = QStringLiteral("σ check, 5°");
  a.result = QJsonObject{{"text", QStringLiteral("Крен ±0.1° — ok")}, {"value", 0.1 + 0.2}};
  const AnalysisRecord stored = storeAnalysis(path, a, "QA");
  QCOMPARE(stored.result, a.result);
  QCOMPARE(stored.reason, a.reason);
  const QByteArray expected = QJsonDocument(a.result).toJson(QJsonDocument::Compact);
  sql::Connection c(path, true);
  QSqlQuery q = sql::run(c,
                         QStringLiteral("SELECT typeof(result_json), CAST(result_json AS BLOB),"
                                        " result_sha256 FROM analyses WHERE id = ?"),
                         {stored.id});
  QVERIFY(q.next());
  QCOMPARE(q.value(0).toString(), QStringLiteral("text"));
  QCOMPARE(q.value(1).toByteArray(), expected);
  QCOMPARE(q.value(2).toString().toLatin1(),
           QCryptographicHash::hash(expected, QCryptographicHash::Sha256).toHex());
  QVERIFY(SessionReader(path).verify().ok());
}

void SessionStoreTest::readsAnalysesWithoutTheirResult() {
  const auto rec = testing::makeRecording(60, 20, 0.1, 6);
  const QString path = record("heads.rbsession", rec, 20);
  const SessionReader reader(path);
  const qint64 run = reader.runs().front().id;
  const AnalysisRecord whole = *reader.latestAnalysis(run, "dynamic");
  QVERIFY(whole.result.contains("psd"));
  using Part = SessionReader::Part;
  for (const AnalysisRecord& head : {*reader.latestAnalysis(run, "dynamic", Part::WithoutResult),
                                     *reader.analysis(whole.id, Part::WithoutResult),
                                     reader.analyses(Part::WithoutResult).front()}) {
    QCOMPARE(head.id, whole.id);
    QCOMPARE(head.revision, whole.revision);
    QCOMPARE(head.parameters, whole.parameters);
    QCOMPARE(head.reason, whole.reason);
    QVERIFY(head.result.isEmpty());
  }
}

void SessionStoreTest::reproductionTo1e12() {
  const auto rec = testing::makeRecording(300, 20, 0.2, 11);
  const QString path = record("repro.rbsession", rec, 5);
  const SessionReader reader(path);
  const auto stored = reader.latestAnalysis(reader.runs().front().id, "dynamic");
  const ReproductionCheck check = checkReproduction(reader, *stored);
  QVERIFY2(check.reproduces(1e-12),
           qPrintable(
               QStringLiteral("worst %1: %2").arg(check.worstKey).arg(check.maxRelativeDeviation)));
  QVERIFY(check.numbersCompared > 100);
  // Independent truth: the device adds white noise of sigma 0.2 deg; 6000 samples estimate it
  // to about 0.2 / sqrt(2 * 6000) ~ 0.002 deg, so 0.01 deg is a safe bound.
  QVERIFY(std::abs(stored->result["error_rms_deg"].toDouble() - 0.2) < 0.01);
  QVERIFY(std::abs(stored->result["bias_deg"].toDouble() - 0.05) < 0.01);
}

void SessionStoreTest::comparesSerialNumbers() {
  QStringList paths;
  const double sigmas[] = {0.1, 0.2, 0.3};
  for (int i = 0; i < 3; ++i) {
    auto meta = testing::exampleMetadata();
    const QString path = record(QStringLiteral("cmp-%1.rbsession").arg(i),
                                testing::makeRecording(300, 10, sigmas[i], 20 + i), 10);
    auto w = SessionWriter::openForAppend(path);
    meta.device.serial = QStringLiteral("SN-%1").arg(i);
    w->updateMetadata(meta);
    w->close();
    paths << path;
  }
  const SessionComparison c = compareSessions(paths);
  QCOMPARE(c.withResult, 3);
  QCOMPARE(c.sessions[1].serial, QStringLiteral("SN-1"));
  // Truth: mean 0.2 and sample std 0.1 of the three noise levels, each estimated to ~0.005.
  QVERIFY(std::abs(c.meanRms_deg - 0.2) < 0.01);
  QVERIFY(std::abs(c.stdRms_deg - 0.1) < 0.01);
  QVERIFY(c.sessions[0].integrityOk);
}

void SessionStoreTest::importsRealSeapathPair() {
  const QString base = rb::test::dataPath("field/openrvdas_NBP1406_seapath");
  rb::io::CsvOptions csv;
  csv.valueColumn = "roll_deg";
  csv.timeColumn = "utc_iso";
  RB_LOAD(a, rb::io::readAngleRecord(
                 (base + "200/psxn23_roll_pitch_heading_heave.csv").toStdString(), csv));
  RB_LOAD(b, rb::io::readAngleRecord(
                 (base + "330/psxn23_roll_pitch_heading_heave.csv").toStdString(), csv));
  const QString path = dir_.filePath("nbp1406.rbsession");
  const qint64 run =
      importRecords(path, testing::exampleMetadata(), {a.series, "seapath200", "seapath200.csv"},
                    {b.series, "seapath330", "seapath330.csv"});
  const SessionReader reader(path);
  QVERIFY(reader.verify().ok());
  const auto stored = reader.latestAnalysis(run, "dynamic");
  QVERIFY(checkReproduction(reader, *stored).reproduces(1e-12));
  // Independent path: the same CSVs straight through the engine, as `rollbench-cli analyze`.
  const auto direct = rb::dsp::analyzeRecords(a.series, b.series);
  QCOMPARE(stored->result["error_rms_deg"].toDouble(), direct.result.errorRms_deg);
  // PROVENANCE.txt: mean roll offset seapath200 - seapath330 = +0.228 deg over the overlap; the
  // bias is device - reference = 330 - 200 = -0.228 deg (0.02 deg allows for the different grid).
  QVERIFY(std::abs(stored->result["bias_deg"].toDouble() + 0.228) < 0.02);
}

// A run whose program ramps for 10 s at each end of 120 s: the device reads 1 deg off during the
// ramps only. Stage 2's default span is the steady part, so sigma is the noise alone; "run" takes
// the ramps in. Both spans round-trip through the stored parameters, and an analysis stored
// before "span" existed reads as "run".
void SessionStoreTest::analysesTheSteadyPartOnly() {
  auto rec = testing::makeRecording(150.0, 50.0, 0.02, 11);  // t = 100 .. 250 s
  const double start = 110.0;
  for (std::size_t i = 0; i < rec.device.size(); ++i) {
    const double t = rec.device.time_s[i];
    if (t < start + 10.0 || t > start + 110.0) rec.device.value[i] += 1.0;
  }
  const QString path = dir_.filePath("steady.rbsession");
  auto w = SessionWriter::create(path, testing::exampleMetadata());
  const StreamId ref = w->addStream({"stand", StreamRole::Reference, "deg", "sim stand", 50});
  const StreamId dev = w->addStream({"sensor", StreamRole::Device, "deg", "sim TSS1", 50});
  const RunId run = w->beginRun(RunKind::Dynamic, "dynamic",
                                QJsonObject{{"duration_s", 120.0}, {"ramp_s", 10.0}}, start);
  w->append(ref, rec.reference.time_s, rec.reference.value);
  w->append(dev, rec.device.time_s, rec.device.value);
  w->endRun(run, RunStatus::Completed, rec.device.time_s.back());
  w->close();
  const SessionReader reader(path);
  const auto info = reader.run(run);
  QVERIFY(info);
  const TimeWindow steady = analysedWindow(*info, "steady");
  QCOMPARE(steady.start_s, 120.0);
  QCOMPARE(steady.end_s, 220.0);
  const auto a = analyzeRun(reader, run, {}).result;
  // The noise's 0.02 deg: within its chi-square spread over 100 s at 50 Hz (5000 samples).
  QVERIFY2(std::abs(a.errorRms_deg / 0.02 - 1.0) < 0.05,
           qPrintable(QString::number(a.errorRms_deg)));
  DynamicParameters whole;
  whole.span = "run";
  const auto b = analyzeRun(reader, run, whole).result;
  QVERIFY2(b.errorRms_deg > 0.3, qPrintable(QString::number(b.errorRms_deg)));
  QCOMPARE(parametersFromJson(parametersToJson(whole)).span, QString("run"));
  QCOMPARE(parametersFromJson(parametersToJson({})).span, QString("steady"));
  QJsonObject old = parametersToJson({});
  old.remove("span");
  QCOMPARE(parametersFromJson(old).span, QString("run"));
  old["span"] = "ramps";
  QVERIFY_THROWS_EXCEPTION(SessionError, parametersFromJson(old));
  // An adaptive stop's whole periods: the steady part cut 40 s after the ramp in, kept through
  // the stored parameters; it never reaches past the steady part's end.
  DynamicParameters cut;
  cut.steadyUntil_s = 40.0;
  const DynamicParameters cutAgain = parametersFromJson(parametersToJson(cut));
  QCOMPARE(cutAgain.steadyUntil_s, 40.0);
  QCOMPARE(analysedWindow(*info, cutAgain).start_s, 120.0);
  QCOMPARE(analysedWindow(*info, cutAgain).end_s, 160.0);
  cut.steadyUntil_s = 500.0;
  QCOMPARE(analysedWindow(*info, cut).end_s, 220.0);
  QVERIFY(!parametersToJson({}).contains("steady_until_s"));
}

// A multisine run (2 lines on whole cycles of its 100 s steady part) between rests, as the recorder
// stores it: begun at the pre-roll, its start then moved to when RUN went. The stand reproduces
// every line at 0.95 of its amplitude (a variance error of 1 - 0.95^2 = 0.0975 per line); the
// device reads 0.98 x + 0.1 deg, and 0.02 deg more in motion, plus 0.005 deg of noise.
void SessionStoreTest::restAndReproductionEnterTheAnalysis() {
  constexpr double kStart = 20.0, kDuration = 120.0, kRamp = 10.0, kPi = std::numbers::pi;
  const double f[] = {0.1, 0.23}, amplitude[] = {5.0, 2.0};
  const auto stand = [&](double t) {
    const double u = t - kStart;
    if (u <= 0 || u >= kDuration) return 0.0;
    const double edge = std::min(u, kDuration - u);
    const double w = edge < kRamp ? 0.5 * (1 - std::cos(kPi * edge / kRamp)) : 1.0;
    return w * 0.95 *
           (amplitude[0] * std::sin(2 * kPi * f[0] * u) +
            amplitude[1] * std::sin(2 * kPi * f[1] * u + 1.0));
  };
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.005);
  rb::dsp::TimedSeries x, y;
  for (int i = 0; i <= 170 * 50; ++i) {
    const double t = i / 50.0, u = t - kStart;
    x.time_s.push_back(t);
    x.value.push_back(stand(t));
    y.time_s.push_back(t + 0.004);
    y.value.push_back(0.98 * stand(t + 0.004) + 0.1 + (u > 0 && u < kDuration ? 0.02 : 0.0) +
                      noise(rng));
  }
  const QJsonObject program{
      {"duration_s", kDuration},
      {"ramp_s", kRamp},
      {"harmonics",
       QJsonArray{QJsonObject{{"frequency_hz", f[0]}, {"amplitude_deg", amplitude[0]}},
                  QJsonObject{{"frequency_hz", f[1]}, {"amplitude_deg", amplitude[1]}}}},
      {"fidelity", QJsonObject{{"band_error_db_max", 0.0}}}};
  const QString path = dir_.filePath("rest.rbsession");
  auto w = SessionWriter::create(path, testing::exampleMetadata());
  const StreamId ref = w->addStream({"stand", StreamRole::Reference, "deg", "sim stand", 50});
  const StreamId dev = w->addStream({"sensor", StreamRole::Device, "deg", "sim TSS1", 50});
  const RunId run = w->beginRun(RunKind::Dynamic, "dynamic", program, kStart - 0.3);
  w->setRunStart(run, kStart);
  w->append(ref, x.time_s, x.value);
  w->append(dev, y.time_s, y.value);
  w->endRun(run, RunStatus::Completed, kStart + kDuration);
  QVERIFY_THROWS_EXCEPTION(SessionError, w->setRunStart(run, kStart));  // no longer running
  w->close();
  const SessionReader reader(path);
  QCOMPARE(reader.run(run)->start_s, kStart);
  const auto a = analyzeRun(reader, run, {}).result;
  QVERIFY(a.staticOffset);
  qInfo("offset at rest %.5f (u %.5f, %.1f s), dynamic bias %.5f, total %.5f",
        a.staticOffset->offset_deg, a.staticOffset->uncertainty_deg, a.staticOffset->duration_s,
        a.dynamicBias_deg, a.totalError_deg);
  QVERIFY(std::fabs(a.staticOffset->offset_deg - 0.1) < 1e-3);
  QVERIFY(std::fabs(a.dynamicBias_deg - 0.02) < 1e-3);
  bool found = false;
  for (const auto& c : a.uncertainty.budget) {
    if (c.source != "target reproduction") continue;
    found = true;
    const double expected = 0.5 * (1 - 0.95 * 0.95) * std::sqrt(a.coherentVariance_deg2);
    QVERIFY2(std::fabs(c.u_deg / expected - 1.0) < 0.02,
             qPrintable(QString("%1 vs %2").arg(c.u_deg).arg(expected)));
  }
  QVERIFY(found);
}

void SessionStoreTest::refusesMisuse() {
  const QString path = dir_.filePath("misuse.rbsession");
  auto w = SessionWriter::create(path, {});
  const StreamId s = w->addStream({"a", StreamRole::Reference});
  QVERIFY_THROWS_EXCEPTION(SessionError, w->addStream({"a", StreamRole::Device}));
  QVERIFY(w->append(s, 1.0, 0.0));
  QVERIFY_THROWS_EXCEPTION(SessionError, w->append(s, 1.0, 0.0));  // not after the previous
  QVERIFY_THROWS_EXCEPTION(SessionError, w->append(s + 99, 2.0, 0.0));
  QVERIFY_THROWS_EXCEPTION(SessionError, w->append(s, NAN, 0.0));
  w->close();
  QVERIFY_THROWS_EXCEPTION(SessionError, SessionWriter::create(path, {}));
  QVERIFY_THROWS_EXCEPTION(SessionError, SessionReader(dir_.filePath("missing.rbsession")));
}

QTEST_APPLESS_MAIN(SessionStoreTest)
#include "tst_session_store.moc"
