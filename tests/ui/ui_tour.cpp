// rollbench_ui_tour: drives the test wizard through every page on the simulators and saves a
// screenshot of each (and of the main window and the session browser) for docs/user-guide.md.
//   rollbench_ui_tour OUTPUT_DIR en|ru [imo]  (under Xvfb: xvfb-run -s "-screen 0 1400x900x24")
// `imo`: only the imo-msc363 test type's pages.
// Not a test: it asserts nothing; the screenshots are looked at by people.
#include <QApplication>
#include <QDir>
#include <QTabWidget>
#include <cstdio>

#include "browser/session_browser.h"
#include "common/language.h"
#include "main/main_window.h"
#include "ui_test_support.h"
#include "wizard/imo_profile_page.h"
#include "wizard/protocol_page.h"

using namespace rb;

namespace {

void save(QWidget& widget, const QString& dir, const QString& name, const QString& language) {
  QApplication::processEvents();
  QTest::qWait(400);  // let coalesced replots land
  const QString path = QDir(dir).filePath(name + "-" + language + ".png");
  widget.grab().save(path);
  std::printf("%s\n", qPrintable(path));
}

bool wait(const std::function<bool()>& done, int ms = 300000) {
  return QTest::qWaitFor(done, ms);
}

void tour(const QString& out, const QString& language, const QTemporaryDir& tmp) {
  ui::LabSettings lab;
  lab.name = language == "ru" ? "Испытательная лаборатория RollBench" : "RollBench test laboratory";
  lab.address = language == "ru" ? "Санкт-Петербург, Кронверкский пр., 49"
                                 : "49 Kronverksky Pr., St Petersburg";
  lab.authorisingPersons = {language == "ru" ? "И. И. Иванов" : "I. Ivanov"};
  lab.nssDirectory = tmp.filePath("nss");
  hw::TestLifecycle test;
  ui::TestWizard wizard(test, lab, tmp.filePath("sessions"));
  wizard.resize(1024, 700);  // the smallest screen a lab PC has (issue 13)
  wizard.show();
  wizard.prefillDemo(test::demoRecordPath());
  test::child<QDoubleSpinBox>(wizard.setupPage(), "speed")->setValue(20);
  save(wizard, out, "wizard-1-setup", language);
  wizard.next();
  wizard.conditionsPage()->compute();
  wait([&] { return wizard.conditionsPage()->isComplete(); });
  wizard.conditionsPage()->setLeverArms("0.3", "8");  // an inclinometer high on the bridge
  save(wizard, out, "wizard-2-conditions", language);
  wizard.programPage()->setDuration(300);
  wizard.programPage()->setHarmonics(40);
  wizard.next();
  wait([&] { return wizard.programPage()->isComplete(); });
  save(wizard, out, "wizard-3-program", language);
  wizard.next();
  // The sensor at rest: half a minute of device time, its Allan deviation.
  wizard.restPage()->setDuration_min(0.5);
  wizard.restPage()->run();
  wait([&] { return !wizard.restPage()->busy(); });
  save(wizard, out, "wizard-3b-rest", language);
  wizard.next();
  wizard.linearityPage()->setGrid("3, 5, 7, 10", "2, 5, 10", 6);
  wizard.linearityPage()->run();
  wait([&] { return !wizard.linearityPage()->running(); });
  save(wizard, out, "wizard-4-linearity", language);
  wizard.next();
  wizard.recordingPage()->start();
  wait([&] {
    return wizard.recordingPage()->liveAnalyses() >= 6 || wizard.recordingPage()->finished();
  });
  save(wizard, out, "wizard-5-recording", language);
  wait([&] { return wizard.recordingPage()->finished(); });
  wizard.next();
  wait([&] { return wizard.resultsPage()->isComplete(); });
  wizard.resultsPage()->setFieldTrialSigma(0.28);
  save(wizard, out, "wizard-6-results", language);
  auto* plots = test::child<QTabWidget>(wizard.resultsPage(), "resultPlots");
  plots->setCurrentWidget(test::child<QWidget>(wizard.resultsPage(), "predictionTab"));
  save(wizard, out, "wizard-6-results-prediction", language);
  plots->setCurrentIndex(0);
  wizard.next();
  wizard.protocolPage()->setLanguage(language);
  wizard.protocolPage()->issue();
  wait([&] { return !wizard.protocolPage()->busy(); });
  save(wizard, out, "wizard-7-protocol", language);
  wizard.next();
}

// The imo-msc363 test type: its profile page with the defaults, and its criteria on the results
// page after the three parts (about 1200 s of stand time, 30 s at 40x).
void imoTour(const QString& out, const QString& language, const QTemporaryDir& tmp) {
  hw::TestLifecycle test;
  ui::TestWizard wizard(test, {}, tmp.filePath("imo-sessions"));
  wizard.resize(1024, 700);
  wizard.show();
  wizard.prefillDemo(test::demoRecordPath());
  auto* type = test::child<QComboBox>(wizard.setupPage(), "testType");
  type->setCurrentIndex(type->findData(QStringLiteral("imo-msc363")));
  test::child<QDoubleSpinBox>(wizard.setupPage(), "speed")->setValue(40);
  wizard.next();
  wait([&] { return wizard.currentId() == ui::TestWizard::Conditions; });
  wizard.conditionsPage()->compute();
  wait([&] { return wizard.conditionsPage()->isComplete(); });
  wizard.next();
  save(wizard, out, "wizard-imo-profile", language);
  wizard.next();
  wait([&] { return wizard.currentId() == ui::TestWizard::Recording; });
  wizard.recordingPage()->start();
  wait([&] { return wizard.recordingPage()->finished(); });
  wizard.next();
  wait([&] { return wizard.resultsPage()->isComplete(); });
  save(wizard, out, "wizard-imo-results", language);
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  if (argc < 3) {
    std::fprintf(stderr, "usage: rollbench_ui_tour OUTPUT_DIR en|ru\n");
    return 2;
  }
  const QString out = QString::fromLocal8Bit(argv[1]);
  const QString language = QString::fromLocal8Bit(argv[2]);
  QDir().mkpath(out);
  QTemporaryDir tmp;
  test::isolateSettings(tmp);
  ui::Translation translation;
  if (!translation.install(language)) std::fprintf(stderr, "no translation for %s\n", argv[2]);
  if (argc > 3 && QString::fromLocal8Bit(argv[3]) == "imo") {
    imoTour(out, language, tmp);
    return 0;
  }
  tour(out, language, tmp);
  imoTour(out, language, tmp);
  ui::AppSettings settings;
  settings.setSessionFolder(tmp.filePath("sessions"));
  settings.addRecentSession(
      QDir(tmp.filePath("sessions")).entryInfoList({"*.rbsession"}).value(0).absoluteFilePath());
  hw::TestLifecycle test;
  ui::MainWindow window(settings, test);
  window.resize(1024, 700);
  window.show();
  save(window, out, "main-window", language);
  window.showBrowser();
  wait([&] { return window.browser()->model()->rowCount() > 0; }, 30000);
  save(window, out, "session-browser", language);
  return 0;
}
