// The whole wizard on the simulated stand and sensor in compressed time: setup, the LMG1903
// field record, a synthesised program with an equalisation trial, the linearity grid, the
// recording with live analysis, the results and the signed protocol. Checks that the σ shown is
// the core's result for the same session, that the linearity gains are those of the simulated
// sensor, and that the session and the signed protocol exist and verify.
#include <QtTest>
#include <cmath>

#include "drivers/settings.h"
#include "report/preview.h"
#include "report/protocol.h"
#include "session/session_review.h"
#include "sim/sensor_model.h"
#include "ui_test_support.h"
#include "wizard/protocol_page.h"

using namespace rb;

namespace {

// Time compression of the simulators: a 120 s program runs in about 3 s.
constexpr double kSpeed = 40.0;
constexpr double kSensorRate_hz = 50.0;
constexpr double kProgram_s = 120.0;

// Gain of the simulated sensor at a period: its static gain times the magnitude of its lag
// (first order: 1/sqrt(1 + (f/fc)^2); second order: the standard resonance formula).
double expectedGain(const hw::SensorModelParams& p, double period_s) {
  const double r = (1.0 / period_s) / p.bandwidth_hz;
  double lag = 1.0;
  if (p.lagOrder == 1) lag = 1.0 / std::sqrt(1.0 + r * r);
  if (p.lagOrder == 2)
    lag = 1.0 / std::sqrt(std::pow(1 - r * r, 2) + std::pow(2 * p.damping * r, 2));
  return p.gain * lag;
}

}  // namespace

class TestWizardEndToEnd : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void wholeWizardOnSimulators();

 private:
  QTemporaryDir dir_;
};

void TestWizardEndToEnd::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
}

void TestWizardEndToEnd::wholeWizardOnSimulators() {
  ui::LabSettings lab;
  lab.name = "RollBench test lab";
  lab.address = "1 Test Street";
  lab.authorisingPersons = {"I. Ivanov"};
  lab.nssDirectory = dir_.filePath("nss");
  hw::TestLifecycle test;
  ui::TestWizard wizard(test, lab, dir_.filePath("sessions"));
  test::ErrorLog errors;
  wizard.setErrorHandler(errors.handler());
  wizard.show();

  // 1-3: setup, the field record's spectrum, a short program.
  QVERIFY(test::passSetup(wizard, kSpeed, kSensorRate_hz, "inclinometer"));
  QVERIFY(test::passConditions(wizard, kProgram_s, 24));
  const auto& conditions = *wizard.context().conditions;
  // LMG1903: the roll peak near 0.068 Hz (period ~14.7 s, PROVENANCE.txt)
  QVERIFY2(std::abs(conditions.spectrum.peakFrequency_hz - 0.068) < 0.01,
           qPrintable(QString::number(conditions.spectrum.peakFrequency_hz)));
  // At most one harmonic per line of the whole-cycle grid (1/120 s) inside the roll band.
  const auto harmonics = wizard.context().program->harmonics.size();
  QVERIFY2(harmonics >= 8 && harmonics <= 24, qPrintable(QString::number(harmonics)));

  // One equalisation trial on the simulated servo.
  wizard.programPage()->startTrial();
  QTRY_VERIFY_WITH_TIMEOUT(!wizard.programPage()->busy(), 120000);
  QVERIFY2(errors.messages.isEmpty(), qPrintable(errors.messages.join('\n')));
  QVERIFY(test::passRest(wizard));
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Linearity));

  // 4: linearity on a 3 x 2 grid; K against the simulated sensor's own gain.
  wizard.linearityPage()->setGrid("3, 5, 10", "2, 10", 8);
  wizard.linearityPage()->run();
  QTRY_VERIFY_WITH_TIMEOUT(!wizard.linearityPage()->running(), 300000);
  QVERIFY2(errors.messages.isEmpty(), qPrintable(errors.messages.join('\n')));
  const auto& table = wizard.linearityPage()->table();
  QCOMPARE(int(table.points.size()), 6);
  const auto preset = hw::sensorPreset("inclinometer");  // chosen in passSetup
  for (const auto& point : table.points) {
    // Printed for every point, so a CI log shows the margin and not only a failure.
    const double expected = expectedGain(preset, point.period_s);
    qInfo("linearity T %g s A %g deg: K %.5f, model %.5f, off by %+.5f", point.period_s,
          point.amplitude_deg, point.gain, expected, point.gain - expected);
    // The model's bound: the sensor's white noise (0.05° per sample) over the 7 fitted cycles at
    // 50 Hz gives a gain error of ~1e-3 at ±2° (1 σ), plus its bias random walk and 0.01°
    // quantisation. The page fits the steady part only (program::steadySpan, from when RUN
    // went): its fit over the ramp out and from the pre-roll's nominal end read up to +6.3e-3
    // at T = 5 s, A = 10°, the lagging sensor's late envelope. The simulators add nothing
    // (hw_sim_timing).
    QVERIFY2(std::abs(point.gain - expected) < 4e-3, qPrintable(QString("T %1 A %2 K %3")
                                                                    .arg(point.period_s)
                                                                    .arg(point.amplitude_deg)
                                                                    .arg(point.gain)));
  }
  QVERIFY(wizard.linearityPage()->isComplete());
  wizard.next();
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Recording));

  // 5: the recording, live analysis at least once.
  wizard.recordingPage()->start();
  QTRY_VERIFY_WITH_TIMEOUT(wizard.recordingPage()->finished(), 300000);
  QVERIFY(!wizard.context().recordingInterrupted);
  QVERIFY(wizard.recordingPage()->liveAnalyses() >= 1);
  wizard.next();  // seals the session on the store's thread, then moves on
  QTRY_COMPARE(wizard.currentId(), int(ui::TestWizard::Results));

  // 6: the σ shown is the core's result for the same session.
  QTRY_VERIFY_WITH_TIMEOUT(wizard.resultsPage()->isComplete(), 120000);
  const QString path = wizard.context().sessionPath;
  {
    const session::SessionReader reader(path);
    const auto run = reader.lastRun(session::RunKind::Dynamic);
    QVERIFY(run);
    QCOMPARE(run->status, session::RunStatus::Completed);
    session::DynamicParameters parameters;
    const auto core = session::analyzeRun(reader, run->id, parameters).result;
    QCOMPARE(wizard.resultsPage()->shownSigma(), ui::formatSigma(core.errorRms_deg));
    const auto stored = reader.latestAnalysis(run->id, "dynamic");
    QVERIFY(stored);
    QCOMPARE(stored->result.value("error_rms_deg").toDouble(), core.errorRms_deg);
    QVERIFY(session::checkReproduction(reader, *stored).reproduces(1e-12));
    // the linearity table went into the session too
    bool linearityStored = false;
    for (const auto& a : reader.analyses()) linearityStored |= a.kind == "linearity";
    QVERIFY(linearityStored);
  }
  // The prediction in service for the field record (tst_results_prediction checks its numbers).
  QVERIFY2(wizard.resultsPage()->prediction(), qPrintable(wizard.resultsPage()->predictionText()));
  wizard.resultsPage()->setFieldTrialSigma(0.28);
  QCOMPARE(*wizard.context().fieldTrialSigma_deg, 0.28);
  QCOMPARE(*wizard.resultsPage()->prediction()->fieldTrial_deg, 0.28);
  wizard.next();  // stores the prediction again, with the sea trial
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Protocol));

  // 7: the signed protocol exists, verifies, and is recorded in the session.
  ui::ProtocolPage* protocol = wizard.protocolPage();
  protocol->issue();
  QTRY_VERIFY_WITH_TIMEOUT(!protocol->busy(), 120000);
  QVERIFY2(errors.messages.isEmpty(), qPrintable(errors.messages.join('\n')));
  QVERIFY(QFileInfo::exists(wizard.context().protocolPath));
  QVERIFY(protocol->signatureValid());
  QVERIFY(protocol->previewPages() >= 1);
  const auto check =
      report::verifyPdf(wizard.context().protocolPath, report::CertificateStore(lab.nssDirectory));
  QVERIFY2(check.ok(), qPrintable(check.problems.join("; ")));
  QFile pdf(wizard.context().protocolPath);
  QVERIFY(pdf.open(QIODevice::ReadOnly));
  const QString text = report::pageTexts(pdf.readAll()).join('\n');
  QVERIFY(text.contains("SN-0042"));
  // Its 8.1 states the results page's prediction as an opinion, with the sea trial entered.
  const auto& predicted = wizard.resultsPage()->prediction()->report.prediction;
  QVERIFY2(text.contains(QString::number(predicted.predictedRms_deg, 'f', 4) + "°, U = " +
                         QString::number(predicted.uncertainty.expanded_deg, 'f', 4) + "°"),
           qPrintable(text.mid(text.indexOf("8.1"), 1200)));
  QVERIFY(text.contains("0.2800°"));  // the sea trial as entered
  QSignalSpy saved(&wizard, &ui::TestWizard::sessionSaved);
  wizard.next();  // Finish
  QCOMPARE(saved.count(), 1);
  const session::SessionReader reader(path);
  QVERIFY(reader.verify().ok());
  QCOMPARE(int(reader.protocols().size()), 1);
  QVERIFY(reader.protocols().front().isSigned);
}

QTEST_MAIN(TestWizardEndToEnd)
#include "tst_wizard_end_to_end.moc"
