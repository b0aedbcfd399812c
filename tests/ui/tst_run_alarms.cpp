// Run-time alarms (issue 13): a sensor that freezes mid-recording while the stand moves, or one
// mounted the wrong way round (it does not follow the stand), raises an alarm on the recording
// page, the session's events keep it, and the run stops as interrupted with the reason — its
// data is worthless.
#include <QDoubleSpinBox>
#include <QLabel>
#include <QtTest>

#include "session/session_reader.h"
#include "ui_test_support.h"

using namespace rb;

class TestRunAlarms : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void flatLinedSensorStopsTheRun();
  void reversedSensorStopsTheRun();
  void nearingALimitWarnsWithoutStopping();
  void grossTrackingErrorStopsTheRun();

 private:
  QTemporaryDir dir_;
};

void TestRunAlarms::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
}

void TestRunAlarms::flatLinedSensorStopsTheRun() {
  test::ShownWizard shown(dir_.filePath("sessions"));
  ui::TestWizard& wizard = shown.wizard;
  // The simulated sensor's developer setting: its output stays put 20 s after it opens.
  constexpr double kFreeze_s = 20.0;
  wizard.setupPage()->setDeviceDefaults({{"sensor/sim", {{"freeze_at_s", kFreeze_s}}}});
  QVERIFY(test::passSetup(wizard, 10, 50));
  QVERIFY(test::passConditions(wizard, 1200, 24));
  QVERIFY(test::passRest(wizard));
  wizard.linearityPage()->setSkipped(true);
  wizard.next();
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Recording));
  ui::RecordingPage* page = wizard.recordingPage();
  auto* alarm = test::child<QLabel>(page, "alarm");
  QVERIFY(!alarm->isVisibleTo(page));
  page->start();
  QVERIFY(page->running());
  QTRY_VERIFY_WITH_TIMEOUT(page->finished(), 120000);
  // The alarm is up, names the fault, and came 3 s (the detector's window) after the freeze.
  QVERIFY(alarm->isVisibleTo(page));
  QVERIFY2(alarm->text().contains("flat-lined sensor"), qPrintable(alarm->text()));
  QVERIFY(wizard.context().recordingInterrupted);
  QVERIFY2(wizard.context().recordingDetail.contains("flat-lined sensor"),
           qPrintable(wizard.context().recordingDetail));

  QSignalSpy closed(&shown.test.session(), &hw::SessionStore::closed);
  wizard.reject();
  QVERIFY(closed.wait(10000));
  session::SessionReader reader(wizard.context().sessionPath);
  const auto run = reader.lastRun(session::RunKind::Dynamic);
  QVERIFY(run);
  QCOMPARE(run->status, session::RunStatus::Interrupted);
  QVERIFY2(run->statusDetail.contains("flat-lined sensor"), qPrintable(run->statusDetail));
  bool stored = false;
  for (const auto& e : reader.audit())
    stored = stored || (e.action == "alarm" && e.detail.contains("flat-lined sensor"));
  QVERIFY(stored);
  // The record ends on the frozen value held for at least the 3 s window, and soon after the
  // freeze: the sensor opened before the recording began, so the freeze came before 20 s of
  // record time; then the window, a health tick and the 2 s stop ramp.
  const auto sensor = reader.streamByRole(session::StreamRole::Device);
  QVERIFY(sensor);
  const auto y = reader.readStream(sensor->id);
  QVERIFY(y.size() > 100);
  QVERIFY2(y.time_s.back() < kFreeze_s + 10.0, qPrintable(QString::number(y.time_s.back())));
  std::size_t first = y.size() - 1;
  while (first > 0 && y.value[first - 1] == y.value.back()) --first;
  QVERIFY2(y.time_s.back() - y.time_s[first] >= 3.0,
           qPrintable(QString::number(y.time_s.back() - y.time_s[first])));
  QVERIFY2(shown.errors.messages.isEmpty(), qPrintable(shown.errors.messages.join('\n')));
}

// The simulated sensor's developer setting reverses its output's sign from the start: every
// sample is -x, and the coherence-loss alarm stops the run after its first full window (40 s
// of the stand, 1 s of lags either side).
void TestRunAlarms::reversedSensorStopsTheRun() {
  test::ShownWizard shown(dir_.filePath("reversed"));
  ui::TestWizard& wizard = shown.wizard;
  wizard.setupPage()->setDeviceDefaults({{"sensor/sim", {{"reverse_at_s", 0.0}}}});
  QVERIFY(test::reachRecording(wizard));
  ui::RecordingPage* page = wizard.recordingPage();
  auto* alarm = test::child<QLabel>(page, "alarm");
  QVERIFY(!alarm->isVisibleTo(page));
  page->start();
  QVERIFY(page->running());
  QTRY_VERIFY_WITH_TIMEOUT(page->finished(), 120000);
  QVERIFY(alarm->isVisibleTo(page));
  QCOMPARE(alarm->property("severity").toString(), QStringLiteral("alarm"));
  QVERIFY2(alarm->text().contains("reversed sensor"), qPrintable(alarm->text()));
  QVERIFY(wizard.context().recordingInterrupted);
  QVERIFY2(wizard.context().recordingDetail.contains("reversed sensor"),
           qPrintable(wizard.context().recordingDetail));

  QSignalSpy closed(&shown.test.session(), &hw::SessionStore::closed);
  wizard.reject();
  QVERIFY(closed.wait(10000));
  session::SessionReader reader(wizard.context().sessionPath);
  const auto run = reader.lastRun(session::RunKind::Dynamic);
  QVERIFY(run);
  QCOMPARE(run->status, session::RunStatus::Interrupted);
  QVERIFY2(run->statusDetail.contains("reversed sensor"), qPrintable(run->statusDetail));
  bool stored = false;
  for (const auto& e : reader.audit())
    stored = stored || (e.action == "alarm" && e.detail.contains("reversed sensor"));
  QVERIFY(stored);
  // The sensor really ran against the stand, and the run stopped soon after the first window:
  // 42 s of record time, a health tick, the 2 s stop ramp.
  const auto sensor = reader.streamByRole(session::StreamRole::Device);
  const auto stand = reader.streamByRole(session::StreamRole::Reference);
  QVERIFY(sensor && stand);
  const auto y = reader.readStream(sensor->id);
  const auto x = reader.readStream(stand->id);
  QVERIFY(y.size() > 1000 && x.size() > 1000);
  QVERIFY2(y.time_s.back() > 42.0 && y.time_s.back() < 50.0,
           qPrintable(QString::number(y.time_s.back())));
  double xy = 0;
  for (std::size_t i = 0, j = 0; i < y.size(); ++i) {
    while (j + 1 < x.size() && x.time_s[j + 1] <= y.time_s[i]) ++j;
    xy += x.value[j] * y.value[i];
  }
  QVERIFY2(xy < 0, qPrintable(QString::number(xy)));
  QVERIFY2(shown.errors.messages.isEmpty(), qPrintable(shown.errors.messages.join('\n')));
}

// A warning: the simulated stand's angle limit is 1.6°, the program made for 1.5° (its peaks at
// 99 % of that, 93 % of the stand's limit): the banner shows the warning in amber, the session
// keeps it, and the run goes on until the operator stops it.
void TestRunAlarms::nearingALimitWarnsWithoutStopping() {
  test::ShownWizard shown(dir_.filePath("limits"));
  ui::TestWizard& wizard = shown.wizard;
  wizard.setupPage()->setDeviceDefaults({{"stand/sim", {{"max_angle", 1.6}}}});
  QVERIFY(test::passSetup(wizard, 10, 50));
  test::child<QDoubleSpinBox>(wizard.programPage(), "maxAngle")->setValue(1.5);
  QVERIFY(test::passConditions(wizard, 1200, 24));
  QVERIFY(test::passRest(wizard));
  wizard.linearityPage()->setSkipped(true);
  wizard.next();
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Recording));
  ui::RecordingPage* page = wizard.recordingPage();
  auto* banner = test::child<QLabel>(page, "alarm");
  page->start();
  QTRY_VERIFY_WITH_TIMEOUT(banner->isVisibleTo(page), 60000);
  QCOMPARE(banner->property("severity").toString(), QStringLiteral("warning"));
  QVERIFY2(banner->text().contains("nearing a stand limit: the stand's angle"),
           qPrintable(banner->text()));
  QVERIFY(page->running());  // a warning does not stop the run
  page->abort();
  QTRY_VERIFY_WITH_TIMEOUT(page->finished(), 60000);
  QCOMPARE(banner->property("severity").toString(), QStringLiteral("warning"));

  QSignalSpy closed(&shown.test.session(), &hw::SessionStore::closed);
  wizard.reject();
  QVERIFY(closed.wait(10000));
  session::SessionReader reader(wizard.context().sessionPath);
  const auto run = reader.lastRun(session::RunKind::Dynamic);
  QVERIFY(run);
  QVERIFY2(!run->statusDetail.contains("limit"), qPrintable(run->statusDetail));
  bool stored = false;
  for (const auto& e : reader.audit())
    stored = stored || (e.action == "warning" && e.detail.contains("nearing a stand limit"));
  QVERIFY(stored);
  QVERIFY2(shown.errors.messages.isEmpty(), qPrintable(shown.errors.messages.join('\n')));
}

// A stand whose servo cannot follow: 0.1 Hz and damping 5 pass about 15 % of a 0.07 Hz roll,
// some 85° late. The stand's angle departs from its program by far more than half of the
// program's RMS, beyond what a delay explains: the gross tracking alarm stops the run.
void TestRunAlarms::grossTrackingErrorStopsTheRun() {
  test::ShownWizard shown(dir_.filePath("tracking"));
  ui::TestWizard& wizard = shown.wizard;
  wizard.setupPage()->setDeviceDefaults(
      {{"stand/sim", {{"servo_hz", 0.1}, {"servo_damping", 5.0}}}});
  QVERIFY(test::reachRecording(wizard));
  ui::RecordingPage* page = wizard.recordingPage();
  auto* alarm = test::child<QLabel>(page, "alarm");
  page->start();
  QTRY_VERIFY_WITH_TIMEOUT(page->finished(), 120000);
  QVERIFY(alarm->isVisibleTo(page));
  QCOMPARE(alarm->property("severity").toString(), QStringLiteral("alarm"));
  QVERIFY2(alarm->text().contains("gross tracking error"), qPrintable(alarm->text()));
  QVERIFY(wizard.context().recordingInterrupted);

  QSignalSpy closed(&shown.test.session(), &hw::SessionStore::closed);
  wizard.reject();
  QVERIFY(closed.wait(10000));
  session::SessionReader reader(wizard.context().sessionPath);
  const auto run = reader.lastRun(session::RunKind::Dynamic);
  QVERIFY(run);
  QCOMPARE(run->status, session::RunStatus::Interrupted);
  QVERIFY2(run->statusDetail.contains("gross tracking error"), qPrintable(run->statusDetail));
  bool stored = false;
  for (const auto& e : reader.audit())
    stored = stored || (e.action == "alarm" && e.detail.contains("gross tracking error"));
  QVERIFY(stored);
  QVERIFY2(shown.errors.messages.isEmpty(), qPrintable(shown.errors.messages.join('\n')));
}

QTEST_MAIN(TestRunAlarms)
#include "tst_run_alarms.moc"
