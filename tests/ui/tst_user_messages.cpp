// Messages that say what was wrong with what the operator did (issue 13, defect 6): no function
// or layer names ("analyzeRecordSpectrum(): fewer than 16 samples" named no file;
// "synthesizeProgram(): …"; "SessionStore: …"), the file or field named, through tr().
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "common/user_message.h"
#include "dsp/error.h"
#include "program/synthesis.h"
#include "ui_test_support.h"

using namespace rb;

class TestUserMessages : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void codeLocationIsNotShown_data();
  void codeLocationIsNotShown();
  void synthesisRefusalIsStatedFromItsFigures();
  void shortFieldRecordNamesTheFile();
  void programBeyondTheStandSaysWhichLimit();

 private:
  QTemporaryDir dir_;
};

void TestUserMessages::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
}

void TestUserMessages::codeLocationIsNotShown_data() {
  QTest::addColumn<QString>("message");
  QTest::addColumn<QString>("shown");
  QTest::newRow("function") << "analyzeRecordSpectrum(): the record has fewer than 16 samples"
                            << "the record has fewer than 16 samples";
  QTest::newRow("method") << "Equaliser::update(): the iterations are used up"
                          << "the iterations are used up";
  QTest::newRow("class") << "SessionWriter: commitInterval_ms must be 1..100, not 0"
                         << "commitInterval_ms must be 1..100, not 0";
  QTest::newRow("a file named") << "/tmp/a.rbsession: not a RollBench session (no schema version)"
                                << "/tmp/a.rbsession: not a RollBench session (no schema version)";
  QTest::newRow("a word") << "Note: the record is short"
                          << "Note: the record is short";
  QTest::newRow("a setting") << "setting 'gain': 'x' is not a valid value"
                             << "setting 'gain': 'x' is not a valid value";
  QTest::newRow("no colon") << "no sensor frame for 2.5 s"
                            << "no sensor frame for 2.5 s";
}

void TestUserMessages::codeLocationIsNotShown() {
  QFETCH(QString, message);
  QFETCH(QString, shown);
  QCOMPARE(ui::userMessage(Error(message.toStdString())), shown);
}

void TestUserMessages::synthesisRefusalIsStatedFromItsFigures() {
  using Q = program::SynthesisRefused::Quantity;
  const program::SynthesisRefused noScaling("synthesizeProgram(): …", Q::Rate, 1.5, 3.52,
                                            std::nullopt);
  QCOMPARE(ui::userMessage(noScaling),
           QString("The program's peak rate is 1.50 times the stand's rate limit (3.5 dB over). "
                   "Scaling the amplitudes down is not allowed: raise the stand's limits or "
                   "allow scaling."));
  const program::SynthesisRefused beyond("…", Q::Acceleration, 40.0, 32.04, 20.0);
  QCOMPARE(ui::userMessage(beyond),
           QString("The program's peak acceleration is 40.00 times the stand's acceleration "
                   "limit (32.0 dB over). Scaling may take off at most 20.0 dB: the target is "
                   "beyond this stand."));
}

void TestUserMessages::shortFieldRecordNamesTheFile() {
  const QString path = dir_.filePath("short.csv");
  {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("t_rel_s,roll_deg\n");
    for (int i = 0; i < 10; ++i)
      f.write(QByteArray::number(i) + "," + QByteArray::number(i % 3) + "\n");
  }
  test::ShownWizard shown(dir_.filePath("sessions"));
  ui::ConditionsPage* page = shown.wizard.conditionsPage();
  page->setFieldRecord(path);
  page->compute();
  QTRY_VERIFY_WITH_TIMEOUT(!page->problem().isEmpty(), 30000);
  const QString problem = page->problem();
  QVERIFY2(problem.contains("short.csv") && problem.contains("10 samples") &&
               problem.contains("at least 16"),
           qPrintable(problem));
  QVERIFY2(!problem.contains("()"), qPrintable(problem));
  QCOMPARE(shown.errors.messages.size(), 1);  // and the same in the wizard's message box
  QVERIFY(shown.errors.messages.front().contains(problem));
}

void TestUserMessages::programBeyondTheStandSaysWhichLimit() {
  test::ShownWizard shown(dir_.filePath("sessions"));
  ui::TestWizard& wizard = shown.wizard;
  QVERIFY(test::passSetup(wizard, 5, 50));
  QVERIFY(test::passConditions(wizard, 120, 8));
  ui::ProgramPage* page = wizard.programPage();
  // The demo's roll (a few degrees) on a stand of ±0.1°: more than the 20 dB scaling may take.
  test::child<QDoubleSpinBox>(page, "maxAngle")->setValue(0.1);
  test::child<QPushButton>(page, "synthesise")->click();
  QTRY_VERIFY_WITH_TIMEOUT(!page->problem().isEmpty(), 60000);
  const QString problem = page->problem();
  QVERIFY2(problem.contains("peak angle") && problem.contains("beyond this stand"),
           qPrintable(problem));
  QVERIFY2(!problem.contains("synthesizeProgram"), qPrintable(problem));
  QVERIFY(shown.errors.messages.join('\n').contains("beyond this stand"));
}

QTEST_MAIN(TestUserMessages)
#include "tst_user_messages.moc"
