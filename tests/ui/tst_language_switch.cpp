// A language switch through the main window's menu, as the composition root applies it
// (app/gui/main.cpp installs the translation; the windows retranslate in place): the wizard keeps
// what was typed, its page and a live run, and its texts, the menus and the number format change
// language both ways. The expected Russian texts come from the compiled translation itself, and
// differ from the English sources, so a text left untranslated fails.
#include <qcustomplot.h>
#include <QMenuBar>
#include <QPushButton>
#include <QtTest>

#include "common/language.h"
#include "main/main_window.h"
#include "ui_test_support.h"

using namespace rb;

namespace {

// The main window, in English, with the composition root's language handling.
struct App {
  explicit App(const QString& sessionFolder) : window(prepared(settings, sessionFolder), test) {
    QObject::connect(&window, &ui::MainWindow::languageChangeRequested, &window,
                     [this](const QString& code) { translation.install(code); });
    translation.install("en");
    window.show();
  }
  ~App() { translation.install("en"); }
  // Chooses the language in the Settings → Language menu, as the operator does.
  bool choose(const QString& name) {
    for (QAction* a : window.menuBar()->findChildren<QAction*>()) {
      if (a->text() == name) {
        a->trigger();
        // To the application, which posts it on to every window.
        for (int pass = 0; pass < 3; ++pass)
          QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
        return true;
      }
    }
    return false;
  }
  static ui::AppSettings& prepared(ui::AppSettings& settings, const QString& sessionFolder) {
    settings.setLanguage("en");
    settings.setSessionFolder(sessionFolder);
    return settings;
  }
  ui::AppSettings settings;
  ui::Translation translation;
  hw::TestLifecycle test;
  ui::MainWindow window;
};

QString translated(const char* context, const char* source) {
  return QCoreApplication::translate(context, source);
}

QString fileMenuTitle(ui::MainWindow& window) {
  return window.menuBar()->actions().value(0)->text();
}

// A plot under `page` with a curve (legend) and an x axis titled so.
bool hasPlot(QWidget* page, const QString& curve, const QString& xAxis) {
  for (QCustomPlot* plot : page->findChildren<QCustomPlot*>()) {
    for (int i = 0; i < plot->graphCount(); ++i)
      if (plot->graph(i)->name() == curve && plot->xAxis->label() == xAxis) return true;
  }
  return false;
}

// An action of a menu (a non-widget object, retranslated through its menu).
bool hasAction(ui::MainWindow& window, const QString& text) {
  for (QAction* a : window.menuBar()->findChildren<QAction*>())
    if (a->text() == text) return true;
  return false;
}

}  // namespace

class TestLanguageSwitch : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void theWizardKeepsWhatWasTypedAndChangesLanguage();
  void aLiveRunGoesOnThroughASwitch();

 private:
  QTemporaryDir dir_;
};

void TestLanguageSwitch::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
}

void TestLanguageSwitch::theWizardKeepsWhatWasTypedAndChangesLanguage() {
  App app(dir_.filePath("typed"));
  ui::TestWizard* wizard = app.window.newTest();
  ui::SetupPage* setup = wizard->setupPage();
  auto* model = test::child<QLineEdit>(setup, "model");
  auto* tolerance = test::child<QDoubleSpinBox>(setup, "tolerance");
  auto* deviceType = test::child<QComboBox>(setup, "deviceType");
  auto* preset = test::child<QComboBox>(setup, "sensorPreset");
  auto* testButton = test::child<QPushButton>(setup, "testConnection");
  model->setText("INC-7");
  tolerance->setValue(0.7);
  deviceType->setEditText("fibre-optic gyro vertical");
  preset->setCurrentText("mems-vg");
  QCOMPARE(setup->title(), QStringLiteral("Test setup"));
  QCOMPARE(testButton->text(), QStringLiteral("&Test connection"));
  const QString englishNext = wizard->buttonText(QWizard::NextButton);

  QVERIFY(app.choose(QStringLiteral("Русский")));
  const QString russianTitle = translated("rb::ui::SetupPage", "Test setup");
  QVERIFY2(russianTitle != "Test setup", "the Russian translation is not loaded");
  QCOMPARE(setup->title(), russianTitle);
  QCOMPARE(testButton->text(), translated("rb::ui::SetupPage", "&Test connection"));
  QCOMPARE(deviceType->itemText(0), translated("rb::ui::SetupPage", "electronic inclinometer"));
  QCOMPARE(fileMenuTitle(app.window), translated("rb::ui::MainWindow", "&File"));
  QVERIFY(hasAction(app.window, translated("rb::ui::MainWindow", "&Quit")));
  QVERIFY(!hasAction(app.window, "&Quit"));
  QVERIFY(hasPlot(wizard->programPage(), translated("rb::ui::ProgramPage", "program"),
                  translated("rb::ui::ProgramPage", "time, s")));
  QCOMPARE(wizard->windowTitle(), translated("rb::ui::TestWizard", "New test"));
  QCOMPARE(wizard->programPage()->title(), translated("rb::ui::ProgramPage", "Stand program"));
  QVERIFY2(wizard->buttonText(QWizard::NextButton) != englishNext,
           qPrintable(wizard->buttonText(QWizard::NextButton)));
  QVERIFY2(tolerance->text().startsWith("0,700"), qPrintable(tolerance->text()));
  // What was typed and chosen, and the page, are kept.
  QCOMPARE(model->text(), QStringLiteral("INC-7"));
  QCOMPARE(tolerance->value(), 0.7);
  QCOMPARE(deviceType->currentText(), QStringLiteral("fibre-optic gyro vertical"));
  QCOMPARE(preset->currentText(), QStringLiteral("mems-vg"));
  QCOMPARE(wizard->currentId(), int(ui::TestWizard::Setup));
  QCOMPARE(app.window.wizard(), wizard);

  QVERIFY(app.choose(QStringLiteral("English")));
  QCOMPARE(setup->title(), QStringLiteral("Test setup"));
  QCOMPARE(testButton->text(), QStringLiteral("&Test connection"));
  QCOMPARE(fileMenuTitle(app.window), QStringLiteral("&File"));
  QVERIFY(hasAction(app.window, "&Quit"));
  QVERIFY(hasPlot(wizard->programPage(), "program", "time, s"));
  QCOMPARE(wizard->buttonText(QWizard::NextButton), englishNext);
  QVERIFY2(tolerance->text().startsWith("0.700"), qPrintable(tolerance->text()));
  QCOMPARE(model->text(), QStringLiteral("INC-7"));
  QCOMPARE(deviceType->currentText(), QStringLiteral("fibre-optic gyro vertical"));
  // The required field keeps its mark in either language.
  QCOMPARE(setup->missingFields(), QStringList({"Serial number", "Operator", "Customer"}));
}

void TestLanguageSwitch::aLiveRunGoesOnThroughASwitch() {
  App app(dir_.filePath("live"));
  ui::TestWizard* wizard = app.window.newTest();
  test::Answers answers;
  wizard->setQuestion(answers.question());
  QVERIFY(test::reachRecording(*wizard));
  QVERIFY(test::recordingMoving(*wizard, app.test));
  const std::optional<qint64> runId = app.test.lastRun().runId;
  const QString serial = wizard->context().metadata.device.serial;

  QVERIFY(app.choose(QStringLiteral("Русский")));
  QCOMPARE(answers.asked, 0);  // nothing to stop
  QCOMPARE(wizard->recordingPage()->title(), translated("rb::ui::RecordingPage", "Recording"));
  QVERIFY(app.test.runLive());
  QVERIFY(wizard->recordingPage()->running());
  // The run goes on: more feedback arrives into the same run.
  const std::size_t before = app.test.lastRun().reference.size();
  QTRY_VERIFY_WITH_TIMEOUT(app.test.lastRun().reference.size() > before + 200, 60000);
  QVERIFY(app.test.lastRun().runId == runId);

  QVERIFY(app.choose(QStringLiteral("English")));
  QCOMPARE(wizard->recordingPage()->title(), QStringLiteral("Recording"));
  QVERIFY(app.test.runLive());
  QCOMPARE(wizard->currentId(), int(ui::TestWizard::Recording));
  QCOMPARE(wizard->context().metadata.device.serial, serial);
  wizard->recordingPage()->abort();
  QTRY_VERIFY_WITH_TIMEOUT(!app.test.runLive(), 30000);
  QCOMPARE(app.test.lastRun().result.reason, QStringLiteral("aborted by the operator"));
}

QTEST_MAIN(TestLanguageSwitch)
#include "tst_language_switch.moc"
