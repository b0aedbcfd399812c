// Page validation: each page refuses to go on while something it needs is missing, and its
// message names what is missing.
#include <QComboBox>
#include <QLineEdit>
#include <QtTest>

#include "ui_test_support.h"

using namespace rb;

class TestWizardPages : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void setupNamesEachMissingField_data();
  void setupNamesEachMissingField();
  void setupRefusesAnInvertedBand();
  void setupCreatesTheSession();
  void conditionsNeedASpectrum();
  void conditionsNameABadFile_data();
  void conditionsNameABadFile();
  void linearityGridMustBeNumbers_data();
  void linearityGridMustBeNumbers();
  void linearityMaySkipStageOne();
  void programAndRecordingNeedTheirWork();

 private:
  QTemporaryDir dir_;
};

void TestWizardPages::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
}

void TestWizardPages::setupNamesEachMissingField_data() {
  QTest::addColumn<QString>("field");
  QTest::addColumn<QString>("named");
  QTest::newRow("model") << "model"
                         << "Model";
  QTest::newRow("serial") << "serial"
                          << "Serial number";
  QTest::newRow("operator") << "operator"
                            << "Operator";
  QTest::newRow("customer") << "customer"
                            << "Customer";
  QTest::newRow("session folder") << "sessionFolder"
                                  << "Session folder";
}

void TestWizardPages::setupNamesEachMissingField() {
  QFETCH(QString, field);
  QFETCH(QString, named);
  ui::TestWizard wizard({}, dir_.path());
  test::ErrorLog errors;
  wizard.setErrorHandler(errors.handler());
  wizard.setupPage()->prefillDemo();
  test::child<QLineEdit>(wizard.setupPage(), field.toLatin1())->clear();
  wizard.show();
  wizard.next();
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Setup));
  QCOMPARE(wizard.setupPage()->missingFields(), QStringList{named});
  QVERIFY2(wizard.setupPage()->problem().contains(named),
           qPrintable(wizard.setupPage()->problem()));
}

void TestWizardPages::setupRefusesAnInvertedBand() {
  ui::TestWizard wizard({}, dir_.path());
  test::ErrorLog errors;
  wizard.setErrorHandler(errors.handler());
  wizard.setupPage()->prefillDemo();
  test::child<QDoubleSpinBox>(wizard.setupPage(), "bandLow")->setValue(2.0);
  test::child<QDoubleSpinBox>(wizard.setupPage(), "bandHigh")->setValue(1.0);
  wizard.show();
  wizard.next();
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Setup));
  QVERIFY(wizard.setupPage()->problem().contains("upper edge"));
}

void TestWizardPages::setupCreatesTheSession() {
  ui::TestWizard wizard({}, dir_.filePath("sessions"));
  test::ErrorLog errors;
  wizard.setErrorHandler(errors.handler());
  wizard.show();
  QVERIFY(test::passSetup(wizard, 10, 50));
  QVERIFY(QFileInfo::exists(wizard.context().sessionPath));
  QVERIFY(wizard.context().sessionPath.endsWith(".rbsession"));
  QCOMPARE(wizard.context().metadata.device.serial, QString("SN-0042"));
  QVERIFY(wizard.context().connections.simulated());
}

void TestWizardPages::conditionsNeedASpectrum() {
  ui::TestWizard wizard({}, dir_.filePath("sessions"));
  test::ErrorLog errors;
  wizard.setErrorHandler(errors.handler());
  wizard.show();
  QVERIFY2(test::passSetup(wizard, 10, 50), qPrintable(errors.messages.join('\n')));
  QVERIFY(!wizard.conditionsPage()->isComplete());
  QVERIFY(!wizard.conditionsPage()->validatePage());
  QVERIFY(wizard.conditionsPage()->problem().contains("spectrum"));
}

void TestWizardPages::conditionsNameABadFile_data() {
  QTest::addColumn<QString>("path");
  QTest::addColumn<QString>("column");
  QTest::addColumn<QString>("named");
  QTest::newRow("missing file") << dir_.filePath("nowhere.csv") << "roll_deg"
                                << "nowhere.csv";
  QTest::newRow("missing column") << test::demoRecordPath() << "yaw_deg"
                                  << "yaw_deg";
}

void TestWizardPages::conditionsNameABadFile() {
  QFETCH(QString, path);
  QFETCH(QString, column);
  QFETCH(QString, named);
  ui::TestWizard wizard({}, dir_.filePath("sessions"));
  test::ErrorLog errors;
  wizard.setErrorHandler(errors.handler());
  wizard.show();
  QVERIFY(test::passSetup(wizard, 10, 50));
  wizard.conditionsPage()->setFieldRecord(path, column);
  wizard.conditionsPage()->compute();
  QTRY_VERIFY(!errors.messages.isEmpty());
  QVERIFY2(errors.messages.first().contains(named), qPrintable(errors.messages.first()));
  QVERIFY(wizard.conditionsPage()->problem().contains(named));
  QVERIFY(!wizard.conditionsPage()->isComplete());
}

void TestWizardPages::linearityGridMustBeNumbers_data() {
  QTest::addColumn<QString>("periods");
  QTest::addColumn<int>("count");
  QTest::newRow("the paper's periods") << "3, 5, 7, 10" << 4;
  QTest::newRow("semicolons and spaces") << "3; 5 7" << 3;
  QTest::newRow("a word") << "3, five" << 0;
  QTest::newRow("a negative period") << "3, -5" << 0;
  QTest::newRow("empty") << "" << 0;
}

void TestWizardPages::linearityGridMustBeNumbers() {
  QFETCH(QString, periods);
  QFETCH(int, count);
  QCOMPARE(int(ui::parseNumberList(periods).size()), count);
}

void TestWizardPages::linearityMaySkipStageOne() {
  ui::TestWizard wizard({}, dir_.filePath("sessions"));
  ui::LinearityPage* page = wizard.linearityPage();
  QVERIFY(!page->isComplete());
  page->setGrid("3, x", "2", 4);
  page->run();
  QVERIFY(page->problem().contains("positive numbers"));
  QVERIFY(!page->running());
  page->setGrid("", "2", 4);
  page->run();
  QVERIFY(page->problem().contains("Periods"));
  page->setSkipped(true);
  QVERIFY(page->isComplete());
  QVERIFY(page->validatePage());
  QVERIFY(wizard.context().linearitySkipped);
}

void TestWizardPages::programAndRecordingNeedTheirWork() {
  ui::TestWizard wizard({}, dir_.filePath("sessions"));
  QVERIFY(!wizard.programPage()->validatePage());
  QVERIFY(wizard.programPage()->problem().contains("Synthesise"));
  QVERIFY(!wizard.recordingPage()->isComplete());
  QVERIFY(!wizard.recordingPage()->validatePage());
  QVERIFY(wizard.recordingPage()->problem().contains("Start the recording"));
}

QTEST_MAIN(TestWizardPages)
#include "tst_wizard_pages.moc"
