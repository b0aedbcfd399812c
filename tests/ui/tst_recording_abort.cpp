// Aborting mid-recording: the stand stops under control, the session keeps what was recorded,
// is sealed, and its dynamic run is marked interrupted with the reason.
#include <QCheckBox>
#include <QtTest>

#include "session/session_reader.h"
#include "ui_test_support.h"

using namespace rb;

class TestRecordingAbort : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void abortKeepsTheSessionInterrupted();

 private:
  QTemporaryDir dir_;
};

void TestRecordingAbort::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
}

void TestRecordingAbort::abortKeepsTheSessionInterrupted() {
  hw::TestLifecycle test;
  ui::TestWizard wizard(test, {}, dir_.filePath("sessions"));
  test::ErrorLog errors;
  wizard.setErrorHandler(errors.handler());
  wizard.show();
  QVERIFY(test::passSetup(wizard, 10, 50));
  // A program long enough that the abort certainly lands in the middle of it.
  QVERIFY(test::passConditions(wizard, 1200, 24));
  QVERIFY(test::passRest(wizard));
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Linearity));
  wizard.linearityPage()->setSkipped(true);
  wizard.next();
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Recording));
  ui::RecordingPage* page = wizard.recordingPage();
  page->start();
  QVERIFY(page->running());
  // Wait for a few seconds of device time to be recorded and analysed live.
  QTRY_VERIFY_WITH_TIMEOUT(page->liveAnalyses() >= 1, 60000);
  page->abort();
  QTRY_VERIFY_WITH_TIMEOUT(page->finished(), 30000);
  QVERIFY(wizard.context().recordingInterrupted);
  QVERIFY(page->isComplete());  // the interrupted record can still be analysed
  QVERIFY2(errors.messages.isEmpty(), qPrintable(errors.messages.join('\n')));
  // Cancel (no run live: no question) seals the session on the store's thread.
  QSignalSpy closed(&test.session(), &hw::SessionStore::closed);
  wizard.reject();
  QVERIFY(closed.wait(10000));

  session::SessionReader reader(wizard.context().sessionPath);
  QVERIFY(reader.closedCleanly());
  const auto run = reader.lastRun(session::RunKind::Dynamic);
  QVERIFY(run);
  QCOMPARE(run->status, session::RunStatus::Interrupted);
  QVERIFY2(run->statusDetail.contains("aborted"), qPrintable(run->statusDetail));
  const auto stand = reader.streamByRole(session::StreamRole::Reference);
  const auto sensor = reader.streamByRole(session::StreamRole::Device);
  QVERIFY(stand && sensor);
  // At 50 Hz, more than the live analysis's minimum of 256 samples was recorded and kept.
  QVERIFY(reader.readStream(sensor->id).size() >= 256);
  QVERIFY(reader.readStream(stand->id).size() >= 256);
  QVERIFY(reader.verify().ok());
}

QTEST_MAIN(TestRecordingAbort)
#include "tst_recording_abort.moc"
