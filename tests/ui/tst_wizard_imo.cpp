// The wizard with the imo-msc363 test type (issue 17) on the simulated stand and the simulated
// paper-like inclinometer sending HRM, in compressed time: setup with the test type, the field
// record's spectrum, the profile's parameters (bad input refused with a message naming the
// field; then shortened: three heel steps, one period, two amplitudes, 120 s of irregular roll),
// the three parts recorded into the session, the results. Checks that the parameters are stored
// with the session and that every criterion and σ shown are session::evaluateImoSession of the
// saved session; and that an abort, a run-time alarm or an instrument without HRM ends the
// parts as the dynamic run ends.
#include <QLineEdit>
#include <QSpinBox>
#include <QTableWidget>
#include <QtTest>

#include "common/language.h"
#include "json/imo_profile_json.h"
#include "program/program_eval.h"
#include "report/preview.h"
#include "session/imo_session.h"
#include "session/session_reader.h"
#include "session/session_verdict.h"
#include "ui_test_support.h"
#include "wizard/imo_profile_page.h"
#include "wizard/protocol_page.h"

using namespace rb;

namespace {

constexpr double kSpeed = 40.0;  // about 360 s of stand time in 9 s

QTableWidget* criteriaTable(ui::TestWizard& wizard) {
  return test::child<QTableWidget>(wizard.resultsPage(), "imoCriteria");
}

// Setup with the imo-msc363 type at `speed`x, the field record, the shortened profile: on the
// recording page.
bool reachImoRecording(ui::TestWizard& wizard, double speed) {
  auto* type = test::child<QComboBox>(wizard.setupPage(), "testType");
  type->setCurrentIndex(type->findData(QString::fromLatin1(program::kImoProfileName)));
  if (!test::passSetup(wizard, speed, 50, "paper-inclinometer")) return false;
  wizard.conditionsPage()->compute();
  if (!QTest::qWaitFor([&] { return wizard.conditionsPage()->isComplete(); }, 30000)) return false;
  wizard.next();
  ui::ImoProfilePage* page = wizard.imoProfilePage();
  test::child<QLineEdit>(page, "imoHeelSteps")->setText("5, -5, 0");
  test::child<QLineEdit>(page, "imoRollPeriods")->setText("8");
  test::child<QLineEdit>(page, "imoRollAmplitudes")->setText("5, 10");
  test::child<QDoubleSpinBox>(page, "imoIrregularDuration")->setValue(120);
  wizard.next();
  return QTest::qWaitFor([&] { return wizard.currentId() == ui::TestWizard::Recording; }, 60000);
}

// The session's runs by name, with their status, once it is sealed (Cancel, no run live).
QMap<QString, session::RunInfo> sealedRuns(ui::TestWizard& wizard, hw::TestLifecycle& test) {
  QSignalSpy closed(&test.session(), &hw::SessionStore::closed);
  wizard.reject();
  if (!closed.wait(10000)) return {};
  QMap<QString, session::RunInfo> runs;
  const session::SessionReader reader(wizard.context().sessionPath);
  for (const auto& run : reader.runs()) runs.insert(run.name, run);
  return runs;
}

}  // namespace

class TestWizardImo : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    test::isolateSettings(dir_);
  }
  void imoProfileOnSimulators();
  void abortEndsTheParts();
  void noHrmEndsTheParts();
  void alarmEndsTheParts();

 private:
  QTemporaryDir dir_;
};

void TestWizardImo::imoProfileOnSimulators() {
  ui::LabSettings lab;
  lab.name = "RollBench test lab";
  lab.authorisingPersons = {"I. Ivanov"};
  lab.nssDirectory = dir_.filePath("nss");
  hw::TestLifecycle lifecycle;
  ui::TestWizard wizard(lifecycle, lab, dir_.filePath("sessions"));
  test::ErrorLog errors;
  wizard.setErrorHandler(errors.handler());
  wizard.show();

  // 1-2: setup with the imo-msc363 test type, the LMG1903 record's spectrum.
  auto* type = test::child<QComboBox>(wizard.setupPage(), "testType");
  type->setCurrentIndex(type->findData(QString::fromLatin1(program::kImoProfileName)));
  QVERIFY(test::passSetup(wizard, kSpeed, 50, "paper-inclinometer"));
  QVERIFY(wizard.context().imo);
  QCOMPARE(wizard.context().connections.sensorSettings.value("hrm_interval").toDouble(), 1.0);
  wizard.conditionsPage()->compute();
  QTRY_VERIFY_WITH_TIMEOUT(wizard.conditionsPage()->isComplete(), 30000);
  wizard.next();
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::ImoProfile));

  // 3: the profile's parameters, shown with their defaults.
  ui::ImoProfilePage* page = wizard.imoProfilePage();
  auto* heel = test::child<QLineEdit>(page, "imoHeelSteps");
  auto* periods = test::child<QLineEdit>(page, "imoRollPeriods");
  auto* amplitudes = test::child<QLineEdit>(page, "imoRollAmplitudes");
  auto* cycles = test::child<QSpinBox>(page, "imoRollCycles");
  auto* irregular = test::child<QDoubleSpinBox>(page, "imoIrregularDuration");
  QCOMPARE(heel->text(), QString("5, 10, 20, -5, -10, -20, 0"));
  QCOMPARE(periods->text(), QString("4, 8, 12"));
  QCOMPARE(amplitudes->text(), QString("2, 5, 10, 15"));
  QCOMPARE(irregular->value(), 300.0);
  QCOMPARE(test::child<QDoubleSpinBox>(page, "imoIrregularRms")->value(), 5.0);
  // Bad input stays on the page with a message naming the field.
  heel->setText("5, ten, 0");
  wizard.next();
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::ImoProfile));
  QVERIFY2(page->problem().contains("Heel steps"), qPrintable(page->problem()));
  heel->setText("5, -5, 0");
  cycles->setValue(0);
  wizard.next();
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::ImoProfile));
  QVERIFY2(page->problem().contains("roll_cycles"), qPrintable(page->problem()));
  // Shortened for a short test.
  cycles->setValue(5);
  periods->setText("8");
  amplitudes->setText("5; 10");
  irregular->setValue(120);
  // Three steps of 5 s transition, 10 s settling and 10 s hold, ending at 0: 75 s.
  const QString plan = test::child<QLabel>(page, "imoPlan")->text();
  QVERIFY2(plan.contains("static heel 75 s") && plan.contains("irregular roll 120 s"),
           qPrintable(plan));
  // The stand's limits are the lab's too: a 10 deg roll does not fit within 8 deg.
  auto* maxAngle = test::child<QDoubleSpinBox>(page, "maxAngle");
  maxAngle->setValue(8);
  QVERIFY2(test::child<QLabel>(page, "imoPlan")->text().contains("Not a profile yet"),
           qPrintable(test::child<QLabel>(page, "imoPlan")->text()));
  maxAngle->setValue(25);
  test::child<QDoubleSpinBox>(page, "maxRate")->setValue(20);
  wizard.next();  // the programs are built on a pool thread, then the wizard moves on
  QTRY_COMPARE_WITH_TIMEOUT(wizard.currentId(), int(ui::TestWizard::Recording), 60000);
  QVERIFY2(errors.messages.isEmpty(), qPrintable(errors.messages.join('\n')));
  QCOMPARE(int(wizard.context().imoRuns.size()), 3);
  QCOMPARE(wizard.context().imoRuns[2].program.duration_s, 120.0);
  for (const auto& run : wizard.context().imoRuns) {  // made inside the limits set here
    QCOMPARE(run.program.limits.maxAngle_deg, 25.0);
    QCOMPARE(run.program.limits.maxRate_dps, 20.0);
    const auto peaks = program::programPeaks(run.program);
    QVERIFY2(peaks.angle_deg <= 25.0 && peaks.rate_dps <= 20.0, qPrintable(run.name));
  }

  // 4: the three parts, one after the other.
  wizard.recordingPage()->start();
  QTRY_VERIFY_WITH_TIMEOUT(wizard.recordingPage()->finished(), 300000);
  QVERIFY2(!wizard.context().recordingInterrupted, qPrintable(wizard.context().recordingDetail));
  wizard.next();  // seals the session
  QTRY_COMPARE_WITH_TIMEOUT(wizard.currentId(), int(ui::TestWizard::Results), 30000);
  QTRY_VERIFY_WITH_TIMEOUT(wizard.resultsPage()->isComplete(), 120000);
  QVERIFY2(errors.messages.isEmpty(), qPrintable(errors.messages.join('\n')));

  // 5: the parameters went into the session; the criteria shown are the core's.
  const QString path = wizard.context().sessionPath;
  const session::SessionReader reader(path);
  QCOMPARE(reader.metadata().profile, QString::fromLatin1(program::kImoProfileName));
  const auto stored = json::imoParamsFromJson(reader.metadata().profileJson, "test");
  QCOMPARE(stored.heelSteps_deg, (std::vector<double>{5, -5, 0}));
  QCOMPARE(stored.rollPeriods_s, std::vector<double>{8});
  QCOMPARE(stored.rollAmplitudes_deg, (std::vector<double>{5, 10}));
  QCOMPARE(stored.irregularDuration_s, 120.0);
  // MSC.363(92) sets no limit on σ: the test type clears the item's tolerance, the criteria
  // decide the session's one verdict, shown as the core decides it.
  QVERIFY(!reader.metadata().device.tolerance_deg);
  const auto verdict = session::decideVerdict(session::verdictInputs(reader));
  QCOMPARE(wizard.resultsPage()->verdictBanner()->word(), ui::verdictWord(verdict.decision));
  int parts = 0;
  for (const auto& run : reader.runs())
    parts += run.name == session::kImoStaticRun || run.name == session::kImoRegularRun ||
             run.name == session::kImoIrregularRun;
  QCOMPARE(parts, 3);
  const auto core = session::evaluateImoSession(reader);
  QTableWidget* table = criteriaTable(wizard);
  QCOMPARE(table->rowCount(), 4);
  for (int row = 0; row < 4; ++row) {
    const auto& c = core.evaluation.criteria[static_cast<std::size_t>(row)];
    const auto& b = c.readings.at(c.binding);  // every criterion has readings
    const QString unit = c.unit == "s" ? QString(" s") : QString("°");
    qInfo("%s: %zu readings, max %.3f, RMS %.3f, binding %.3f / %.3f, U %.3f, %s", c.name.c_str(),
          c.readings.size(), c.maxError, c.rmsError, b.error, b.limit, b.expanded,
          dsp::decisionName(c.decision).c_str());
    QCOMPARE(table->item(row, 0)->data(Qt::UserRole).toString(), QString::fromStdString(c.name));
    QCOMPARE(table->item(row, 1)->data(Qt::UserRole).toULongLong(), qulonglong(c.readings.size()));
    const double values[] = {c.maxError, c.rmsError, b.error, b.limit, b.expanded};
    for (int k = 0; k < 5; ++k) {
      QCOMPARE(table->item(row, 2 + k)->data(Qt::UserRole).toDouble(), values[k]);
      QCOMPARE(table->item(row, 2 + k)->text(), QString::number(values[k], 'f', 3) + unit);
    }
    QCOMPARE(table->item(row, 7)->data(Qt::UserRole).toString(),
             QString::fromStdString(dsp::decisionName(c.decision)));
  }
  QCOMPARE(table->item(0, 0)->text(), QString("heel angle"));
  QVERIFY(core.sigma_deg);
  QCOMPARE(test::child<QLabel>(wizard.resultsPage(), "imoCriteriaNote")->property("sigma"),
           QVariant(ui::formatSigma(*core.sigma_deg)));
  // σ beside them is the results page's σ of the irregular run.
  QCOMPARE(wizard.resultsPage()->shownSigma(), ui::formatSigma(*core.sigma_deg));
  QVERIFY(wizard.context().dynamicRunId == core.irregularRun);
  // A language switch draws the criteria again from the result held, in the new locale.
  {
    ui::Translation translation;
    QVERIFY(translation.install("ru"));
    for (int pass = 0; pass < 3; ++pass)
      QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
    QCOMPARE(table->rowCount(), 4);
    const double rms = core.evaluation.criteria[1].rmsError;
    QCOMPARE(table->item(1, 3)->data(Qt::UserRole).toDouble(), rms);
    QVERIFY2(table->item(1, 3)->text().startsWith(QLocale().toString(rms, 'f', 3)),
             qPrintable(table->item(1, 3)->text()));
    QVERIFY(translation.install("en"));
    for (int pass = 0; pass < 3; ++pass)
      QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
  }
  QCOMPARE(table->item(1, 3)->text(),
           QString::number(core.evaluation.criteria[1].rmsError, 'f', 3) + " s");

  // 6: the protocol is the existing one, with its sections per criterion.
  wizard.next();
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Protocol));
  wizard.protocolPage()->issue();
  QTRY_VERIFY_WITH_TIMEOUT(!wizard.protocolPage()->busy(), 120000);
  QVERIFY2(errors.messages.isEmpty(), qPrintable(errors.messages.join('\n')));
  QFile pdf(wizard.context().protocolPath);
  QVERIFY(pdf.open(QIODevice::ReadOnly));
  const QString text = report::pageTexts(pdf.readAll()).join('\n');
  QVERIFY2(text.count("MSC.363(92) criterion") == 4, qPrintable(text));
}

// Abort in the regular roll: the stand stops under control as in the dynamic run, the run is
// kept interrupted with the reason, the irregular roll is not run, the results are not reached.
void TestWizardImo::abortEndsTheParts() {
  test::ShownWizard shown(dir_.filePath("abort"));
  ui::TestWizard& wizard = shown.wizard;
  QVERIFY(reachImoRecording(wizard, 10));
  ui::RecordingPage* page = wizard.recordingPage();
  page->start();
  QTRY_VERIFY_WITH_TIMEOUT(shown.test.lastRun().name == session::kImoRegularRun &&
                               shown.test.lastRun().reference.size() > 300,
                           60000);
  page->abort();
  QTRY_VERIFY_WITH_TIMEOUT(page->finished(), 30000);
  QVERIFY(wizard.context().recordingInterrupted);
  QVERIFY(!page->isComplete());  // the criteria need every part
  QCOMPARE(shown.test.lastRun().name, QString(session::kImoRegularRun));
  QVERIFY2(shown.errors.messages.isEmpty(), qPrintable(shown.errors.messages.join('\n')));
  const auto runs = sealedRuns(wizard, shown.test);
  QCOMPARE(runs.size(), 2);
  QCOMPARE(runs.value(session::kImoStaticRun).status, session::RunStatus::Completed);
  QCOMPARE(runs.value(session::kImoRegularRun).status, session::RunStatus::Interrupted);
  QVERIFY2(runs.value(session::kImoRegularRun).statusDetail.contains("aborted"),
           qPrintable(runs.value(session::kImoRegularRun).statusDetail));
}

// An instrument that sends no HRM: the static heel runs, then the page says why nothing follows.
void TestWizardImo::noHrmEndsTheParts() {
  test::ShownWizard shown(dir_.filePath("nohrm"));
  ui::TestWizard& wizard = shown.wizard;
  QVERIFY(reachImoRecording(wizard, kSpeed));
  wizard.context().connections.sensorSettings["hrm_interval"] = 0.0;
  ui::RecordingPage* page = wizard.recordingPage();
  page->start();
  QTRY_VERIFY_WITH_TIMEOUT(page->finished(), 60000);
  QVERIFY(!wizard.context().recordingInterrupted);
  QVERIFY(!page->isComplete());
  QVERIFY2(page->problem().contains("no HRM sentence"), qPrintable(page->problem()));
  const auto runs = sealedRuns(wizard, shown.test);
  QCOMPARE(runs.size(), 1);
  QCOMPARE(runs.value(session::kImoStaticRun).status, session::RunStatus::Completed);
}

// A run-time alarm in the static heel (the simulated sensor's output stays put from 20 s while
// the stand moves to the next step): the alarm is up, the run stops interrupted with the reason
// as the dynamic run does, and no other part follows.
void TestWizardImo::alarmEndsTheParts() {
  test::ShownWizard shown(dir_.filePath("alarm"));
  ui::TestWizard& wizard = shown.wizard;
  wizard.setupPage()->setDeviceDefaults({{"sensor/sim", {{"freeze_at_s", 20.0}}}});
  QVERIFY(reachImoRecording(wizard, 10));
  ui::RecordingPage* page = wizard.recordingPage();
  page->start();
  QTRY_VERIFY_WITH_TIMEOUT(page->finished(), 120000);
  auto* alarm = test::child<QLabel>(page, "alarm");
  QVERIFY(alarm->isVisibleTo(page));
  QVERIFY2(alarm->text().contains("flat-lined sensor"), qPrintable(alarm->text()));
  QVERIFY(wizard.context().recordingInterrupted);
  QVERIFY(!page->isComplete());
  const auto runs = sealedRuns(wizard, shown.test);
  QCOMPARE(runs.size(), 1);
  QCOMPARE(runs.value(session::kImoStaticRun).status, session::RunStatus::Interrupted);
  QVERIFY2(runs.value(session::kImoStaticRun).statusDetail.contains("flat-lined sensor"),
           qPrintable(runs.value(session::kImoStaticRun).statusDetail));
}

QTEST_MAIN(TestWizardImo)
#include "tst_wizard_imo.moc"
