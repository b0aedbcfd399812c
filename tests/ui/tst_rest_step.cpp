// The wizard's rest step (issue 15): the stand held still while the simulated inclinometer is
// recorded as a rest run; its Allan deviation on log-log axes, stored as the run's "noise"
// analysis that the budget of sigma reads. Skip leaves no rest run; Stop ramps the stand down.
// Truth: the "inclinometer" preset adds white noise of s = 0.05 deg per sample (sensor_model.h),
// so at tau0 = 1/50 s the Allan deviation is s (NIST SP 1065, white frequency-like noise) with
// the quantisation's q^2/12 (q = 0.01 deg) and the bias walk's K^2 tau0/3 (K = 0.002 deg/s^0.5)
// beside it: sqrt(s^2 + q^2/12 + K^2 tau0 / 3) = 0.05008 deg; the white term N = s sqrt(tau0).
#include <QCheckBox>
#include <QJsonArray>
#include <QPushButton>
#include <QtTest>

#include "plots/allan_plot.h"
#include "session/session_review.h"
#include "ui_test_support.h"

using namespace rb;

namespace {

bool onRest(ui::TestWizard& wizard, double speed) {
  if (!test::passSetup(wizard, speed, 50)) return false;
  if (!test::passConditions(wizard, 120, 8)) return false;
  wizard.next();
  return wizard.currentId() == ui::TestWizard::Rest;
}

// Cancel seals the session on the store's thread.
bool closeSession(ui::TestWizard& wizard, hw::TestLifecycle& test) {
  QSignalSpy closed(&test.session(), &hw::SessionStore::closed);
  wizard.reject();
  return closed.wait(10000);
}

}  // namespace

class TestRestStep : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    test::isolateSettings(dir_);
  }
  void recordsAnalysesAndStoresTheNoise();
  void skipLeavesNoRestRun();
  void stopRampsTheStandDown();

 private:
  QTemporaryDir dir_;
};

void TestRestStep::recordsAnalysesAndStoresTheNoise() {
  test::ShownWizard shown(dir_.filePath("rest"));
  ui::TestWizard& wizard = shown.wizard;
  QVERIFY(onRest(wizard, 20));
  ui::RestPage* page = wizard.restPage();
  QVERIFY(!page->isComplete());  // run it or skip it
  page->setDuration_min(1.0);    // 60 s of device time, 3 s at 20x
  page->run();
  QVERIFY(page->running());
  QTRY_VERIFY_WITH_TIMEOUT(!page->busy(), 60000);
  QVERIFY2(shown.errors.messages.isEmpty(), qPrintable(shown.errors.messages.join('\n')));
  QVERIFY2(page->problem().isEmpty(), qPrintable(page->problem()));
  QVERIFY(page->isComplete());
  const QJsonObject r = page->result();
  QCOMPARE(r["deviation"].toString(), QStringLiteral("oadev"));
  const QJsonArray tau = r["tau_s"].toArray(), sigma = r["sigma"].toArray();
  // Octave taus of a 3000-sample record at 50 Hz: 0.02 s ... 10.24 s (m up to (N-1)/4).
  QVERIFY2(tau.size() >= 9, qPrintable(QString::number(tau.size())));
  QVERIFY2(std::fabs(r["rate_hz"].toDouble() - 50) < 0.5,
           qPrintable(QString::number(r["rate_hz"].toDouble())));
  QVERIFY(std::fabs(tau[0].toDouble() - 0.02) < 2e-4);
  // sigma(tau0) against 0.05008 deg: its 68 % interval at ~3000 terms is about +-1.3 %; 5 %.
  QVERIFY2(std::fabs(sigma[0].toDouble() / 0.05008 - 1) < 0.05,
           qPrintable(QString::number(sigma[0].toDouble())));
  const double n = r["noise"].toObject()["white_noise"].toObject()["value"].toDouble();
  qInfo(
      "rest: %d taus, sigma(0.02 s) = %.5g deg (truth 0.05008), N = %.5g deg s^0.5 (truth "
      "%.5g)",
      int(tau.size()), sigma[0].toDouble(), n, 0.05 * std::sqrt(0.02));
  QVERIFY2(std::fabs(n / (0.05 * std::sqrt(0.02)) - 1) < 0.1, qPrintable(QString::number(n)));
  // The plot: log-log, one point per tau, the slopes annotated.
  QVERIFY(page->plot()->logX() && page->plot()->logY());
  QCOMPARE(page->plot()->pointCount(), int(tau.size()));
  QVERIFY2(page->plot()->annotations().join(' ').contains("N = "),
           qPrintable(page->plot()->annotations().join(" | ")));
  auto* table = test::child<QTableWidget>(page, "noiseTable");
  QVERIFY(table->rowCount() >= 5);
  wizard.next();
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Linearity));

  const QString path = wizard.context().sessionPath;
  QVERIFY(closeSession(wizard, shown.test));
  const session::SessionReader reader(path);
  const auto run = reader.lastRun(session::RunKind::Rest);
  QVERIFY(run);
  QCOMPARE(run->status, session::RunStatus::Completed);
  QVERIFY(run->program["waveform"].isObject() || run->program.contains("waveform"));
  const auto stored = reader.latestAnalysis(run->id, QStringLiteral("noise"));
  QVERIFY(stored);
  QCOMPARE(stored->result["tau_s"].toArray(), tau);
  QCOMPARE(stored->result["sigma"].toArray(), sigma);
  // What the budget of sigma reads from it.
  const auto noise = session::restNoiseOf(reader);
  QVERIFY(noise);
  QCOMPARE(noise->tau_s.size(), std::size_t(tau.size()));
  QVERIFY(std::fabs(noise->record_s - 60) < 2);
  QVERIFY(reader.verify().ok());
}

void TestRestStep::skipLeavesNoRestRun() {
  test::ShownWizard shown(dir_.filePath("skip"));
  ui::TestWizard& wizard = shown.wizard;
  QVERIFY(onRest(wizard, 20));
  ui::RestPage* page = wizard.restPage();
  wizard.next();  // neither run nor skipped: stays
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Rest));
  test::child<QCheckBox>(page, "skipRest")->setChecked(true);
  QVERIFY(page->isComplete());
  wizard.next();
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Linearity));
  const QString path = wizard.context().sessionPath;
  QVERIFY(closeSession(wizard, shown.test));
  const session::SessionReader reader(path);
  QVERIFY(!reader.lastRun(session::RunKind::Rest));
  for (const auto& a : reader.analyses()) QVERIFY(a.kind != "noise");
  QVERIFY(!session::restNoiseOf(reader));
}

void TestRestStep::stopRampsTheStandDown() {
  test::ShownWizard shown(dir_.filePath("stop"));
  ui::TestWizard& wizard = shown.wizard;
  QVERIFY(onRest(wizard, 10));
  ui::RestPage* page = wizard.restPage();
  page->setDuration_min(10);  // 60 s of host time at 10x: the stop lands inside it
  page->run();
  QVERIFY(page->running());
  QTRY_VERIFY_WITH_TIMEOUT(shown.test.lastRun().device.size() > 200, 60000);
  test::child<QPushButton>(page, "stopRest")->click();
  QTRY_VERIFY_WITH_TIMEOUT(!page->busy(), 30000);
  const auto& last = shown.test.lastRun();
  QCOMPARE(last.kind, session::RunKind::Rest);
  QCOMPARE(last.result.outcome, hw::RunOutcome::Interrupted);
  QVERIFY2(last.result.reason.contains("stopped by the operator"), qPrintable(last.result.reason));
  // The stand reported rest (#E,102) after its controlled stop.
  bool atRest = false;
  for (const auto& e : last.events) atRest = atRest || e.text.startsWith("#E,102");
  QVERIFY(atRest);
  QVERIFY(!shown.test.runLive());
  QVERIFY(!page->isComplete());
  QVERIFY(page->result().isEmpty());
  QVERIFY2(page->problem().contains("did not complete"), qPrintable(page->problem()));
}

QTEST_MAIN(TestRestStep)
#include "tst_rest_step.moc"
