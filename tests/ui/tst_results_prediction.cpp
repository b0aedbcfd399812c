// The results page's prediction in service (issue 15): on a stored session (a two-tone stand run,
// 9 s and 5 s, of a sensor with white noise; lever arms 0.5 m on the stand, 3 m on the ship),
// for a sea model and for the LMG1903 field record, the σ and U the page shows are
// program::predictInService computed here independently from the same stored run (its streams
// aligned over the analysed window, H estimated, moved between the lever arms) to 1e-9 relative;
// the share of the roll outside the band the two tones cover is shown with its warning; the
// prediction is stored as a "prediction" analysis, again with the sea trial's σ once entered.
#include <QtTest>
#include <cmath>

#include "io/csv_reader.h"
#include "program/roll_response.h"
#include "sample_sessions.h"
#include "session/session_reader.h"
#include "session/session_review.h"
#include "ui_test_support.h"

using namespace rb;

namespace {

constexpr double kStandArm_m = 0.5, kShipArm_m = 3.0;

// The prediction from the raw streams, without the session's prediction code.
program::ServicePrediction independent(const QString& path,
                                       const program::ConditionSpectrum& condition) {
  const session::SessionReader reader(path);
  const auto run = reader.lastRun(session::RunKind::Dynamic);
  const auto window = session::analysedWindow(*run, session::DynamicParameters{});
  const auto ref =
      reader.readStream(reader.streamByRole(session::StreamRole::Reference)->id, window);
  const auto dev = reader.readStream(reader.streamByRole(session::StreamRole::Device)->id, window);
  const auto aligned = dsp::alignRecords(ref, dev);
  auto response = program::estimateStandResponse(aligned.reference.value, aligned.device.value,
                                                 aligned.reference.rate_hz, aligned.valid);
  program::moveLeverArm(response, kStandArm_m, kShipArm_m);
  return program::predictInService(response, condition);
}

double relative(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

// The results page's "In service" tab for these conditions, computed and shown; its σ and U as
// shown against `truth` to 1e-9 relative (callers stop on QTest::currentTestFailed()).
void checkShownPrediction(ui::ResultsPage& page, const program::ServicePrediction& truth,
                          const char* name) {
  page.initializePage();
  QTRY_VERIFY_WITH_TIMEOUT(page.isComplete(), 60000);
  QVERIFY2(page.prediction(), qPrintable(page.predictionText()));
  auto* label = test::child<QLabel>(&page, "prediction");
  const double sigma = label->property("predictedSigma").toDouble();
  const double U = label->property("predictedU").toDouble();
  qInfo("%s: shown sigma %.6f U %.6f, independent %.6f %.6f, uncovered %.3f", name, sigma, U,
        truth.predictedRms_deg, truth.uncertainty.expanded_deg, truth.uncoveredShare);
  QVERIFY(relative(sigma, truth.predictedRms_deg) < 1e-9);
  QVERIFY(relative(U, truth.uncertainty.expanded_deg) < 1e-9);
}

int storedPredictions(const QString& path) {
  int n = 0;
  for (const auto& a : session::SessionReader(path).analyses()) n += a.kind == "prediction";
  return n;
}

}  // namespace

class TestResultsPrediction : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  // A fresh session per test: each stores its own predictions.
  QString session(const char* name) {
    return test::writeSampleSession(dir_.filePath(name), {}, kStandArm_m, kShipArm_m);
  }

  static void open(ui::TestContext& context, const QString& path) {
    const session::SessionReader reader(path);
    context.sessionPath = path;
    context.dynamicRunId = reader.lastRun(session::RunKind::Dynamic)->id;
    context.metadata = reader.metadata();
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    test::isolateSettings(dir_);
  }

  void seaModel() {
    const QString path = session("sea.rbsession");
    ui::TestContext context;
    open(context, path);
    program::SeaState sea;
    sea.significantHeight_m = 3.0;
    sea.peakPeriod_s = 9.0;
    const program::RollModel roll{14.7, 0.1, 1.0};  // LMG1903's roll period
    ui::OperatingConditions c;
    c.source = "JONSWAP Hs 3 m Tp 9 s, roll period 14.7 s";
    c.spectrum.psd = program::rollSpectrum(program::SeaSpectrum(sea), roll);
    context.conditions = c;
    ui::ResultsPage page(context);
    const auto truth = independent(path, {c.spectrum.psd, 0.0, 0.0});
    checkShownPrediction(page, truth, "sea model");
    if (QTest::currentTestFailed()) return;
    auto* label = test::child<QLabel>(&page, "prediction");
    QVERIFY(page.prediction()->leverArmsApplied);
    // The text shows the same numbers, rounded as shown.
    const QString text = page.predictionText();
    QVERIFY2(text.contains(QLocale().toString(truth.predictedRms_deg, 'f', 4) + "° ± " +
                           QLocale().toString(truth.uncertainty.expanded_deg, 'f', 4) + "°"),
             qPrintable(text));
    // The ship rolls at 14.7 s, below the 9 s tone: part of it (0.8 %) lies outside what the
    // stand covered.
    QVERIFY(truth.uncoveredShare > 0.005);
    QVERIFY(relative(label->property("uncoveredShare").toDouble(), truth.uncoveredShare) < 1e-9);
    QVERIFY2(text.contains(QLocale().toString(100.0 * truth.uncoveredShare, 'f', 1) +
                           " % of the roll's variance lies outside that band: not extrapolated"),
             qPrintable(text));
    QVERIFY(text.contains("on the stand 0.5 m, on the ship 3 m"));
    QCOMPARE(storedPredictions(path), 1);

    // The sea trial: E_n against it, and the prediction stored again with it on moving on.
    page.setFieldTrialSigma(0.2);
    QVERIFY(page.prediction()->enPredictionField);
    const double en = std::abs(truth.predictedRms_deg - 0.2) / truth.uncertainty.expanded_deg;
    QVERIFY(relative(*page.prediction()->enPredictionField, en) < 1e-9);
    QVERIFY2(page.predictionText().contains("σ of the sea trial 0.2000°"),
             qPrintable(page.predictionText()));
    QVERIFY(page.validatePage());
    QCOMPARE(storedPredictions(path), 2);
    QVERIFY(page.validatePage());  // nothing changed: nothing stored
    QCOMPARE(storedPredictions(path), 2);
    const session::SessionReader reader(path);
    std::optional<session::AnalysisRecord> last;
    for (const auto& a : reader.analyses())
      if (a.kind == "prediction") last = a;
    QCOMPARE(last->result["field_trial"].toObject()["error_rms_deg"].toDouble(), 0.2);
    QCOMPARE(last->result["predicted_error_rms_deg"].toDouble(),
             page.prediction()->report.prediction.predictedRms_deg);
  }

  void fieldRecord() {
    const QString path = session("field.rbsession");
    ui::TestContext context;
    open(context, path);
    io::CsvOptions csv;
    csv.valueColumn = "roll_deg";
    const auto record = io::readAngleRecord(test::demoRecordPath().toStdString(), csv);
    ui::OperatingConditions c;
    c.source = "LMG1903_seapath_roll.csv";
    c.record = record.series;
    c.spectrum = program::analyzeRecordSpectrum(record.series);
    context.conditions = c;
    ui::ResultsPage page(context);
    const auto truth = independent(path, program::recordCondition(record.series));
    checkShownPrediction(page, truth, "LMG1903");
    if (QTest::currentTestFailed()) return;
    // The record's sampling enters U (a field record is not exact like a model).
    QVERIFY(page.prediction()->report.conditionDuration_s > 1000);
    // LMG1903's roll peaks near 14.7 s, beyond the 9 s tone: part of it is uncovered.
    QVERIFY(truth.uncoveredShare > 0.01);
    QVERIFY(page.predictionText().contains("not extrapolated"));
  }

  // The conditions page takes each lever arm or none, and refuses what is not a height.
  void leverArmsEntered() {
    hw::TestLifecycle test;
    ui::TestContext context;
    context.conditions = ui::OperatingConditions{};
    ui::ConditionsPage page(context, test);
    page.setLeverArms("high", "");
    QVERIFY(!page.validatePage());
    page.setLeverArms("", "150");  // beyond +-100 m, as the CLI refuses it
    QVERIFY(!page.validatePage());
    QVERIFY(!context.metadata.standLeverArm_m && !context.metadata.shipLeverArm_m);
    page.setLeverArms("0.5", "");
    QVERIFY(page.validatePage());
    QCOMPARE(*context.metadata.standLeverArm_m, 0.5);
    QVERIFY(!context.metadata.shipLeverArm_m);  // not given
    page.setLeverArms("-1.25", "12");
    QVERIFY(page.validatePage());
    QCOMPARE(*context.metadata.standLeverArm_m, -1.25);
    QCOMPARE(*context.metadata.shipLeverArm_m, 12.0);
  }

  void noConditionNoPrediction() {
    const QString path = session("none.rbsession");
    ui::TestContext context;
    open(context, path);
    ui::ResultsPage page(context);
    page.initializePage();
    QTRY_VERIFY_WITH_TIMEOUT(page.isComplete(), 60000);
    QVERIFY(!page.prediction());
    QVERIFY(page.predictionText().contains("no operating condition"));
    QCOMPARE(storedPredictions(path), 0);
  }
};

QTEST_MAIN(TestResultsPrediction)
#include "tst_results_prediction.moc"
