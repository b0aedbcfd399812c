// rollbench: the GUI's composition root. Creates the settings, the translation, the owner of
// the test's devices, threads and session (hw::TestLifecycle) and the main window, connects
// them, and shuts them down in order (the window, then the test: a live run stopped and its
// thread joined, the session sealed and its thread joined); everything else lives in ui/.
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QEvent>
#include <QFileInfo>
#include <QTimer>
#include <cstdio>
#include <memory>

#include "common/app_settings.h"
#include "common/language.h"
#include "main/main_window.h"
#include "recorder/test_lifecycle.h"
#include "version/version.h"
#include "wizard/test_wizard.h"

namespace {

// The demo's field record: $ROLLBENCH_DEMO_RECORD, the installed copy, or the source tree's.
QString demoRecord() {
  const QString fromEnvironment = qEnvironmentVariable("ROLLBENCH_DEMO_RECORD");
  for (const QString& path : {fromEnvironment, QStringLiteral(ROLLBENCH_INSTALLED_DEMO_RECORD),
                              QStringLiteral(ROLLBENCH_SOURCE_DEMO_RECORD)}) {
    if (!path.isEmpty() && QFileInfo::exists(path)) return path;
  }
  return {};
}

// Reports the time from the start of main() to the main window's first paint, then quits.
class FirstPaint : public QObject {
 public:
  explicit FirstPaint(const QElapsedTimer& clock) : clock_(clock) {}

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Paint && !reported_) {
      reported_ = true;
      std::printf("main window painted after %.1f ms\n",
                  static_cast<double>(clock_.nsecsElapsed()) / 1e6);
      QTimer::singleShot(0, qApp, &QCoreApplication::quit);
    }
    return QObject::eventFilter(watched, event);
  }

 private:
  const QElapsedTimer& clock_;
  bool reported_ = false;
};

class Gui {
 public:
  explicit Gui(bool demo) : demo_(demo), openDemo_(demo) {
    translation_.install(rb::ui::resolveLanguage(settings_.language()));
    build();
  }
  ~Gui() { window_.reset(); }  // the window (and any wizard) before the test and the translation
  rb::ui::MainWindow& window() { return *window_; }

 private:
  void build() {
    window_ = std::make_unique<rb::ui::MainWindow>(settings_, test_);
    window_->setDemo(demoRecord(), demo_);
    // A new language is installed in place: every window retranslates itself (LanguageChange),
    // so an open wizard keeps what was typed, its page and a live run.
    QObject::connect(window_.get(), &rb::ui::MainWindow::languageChangeRequested, window_.get(),
                     [this](const QString& code) { translation_.install(code); });
    window_->show();
    if (openDemo_) window_->newTest();
    openDemo_ = false;
  }

  rb::ui::AppSettings settings_;
  rb::ui::Translation translation_;
  rb::hw::TestLifecycle test_;
  std::unique_ptr<rb::ui::MainWindow> window_;
  bool demo_, openDemo_;
};

}  // namespace

int main(int argc, char** argv) {
  QElapsedTimer sinceStart;
  sinceStart.start();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("RollBench");
  QApplication::setApplicationName("rollbench");
  QApplication::setApplicationVersion(rb::kVersion);
  QApplication::setWindowIcon(QIcon(":/icons/rollbench.svg"));
  QCommandLineParser parser;
  parser.setApplicationDescription("RollBench: dynamic error of navigation sensors");
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption demo("demo", "Open the test wizard with the demo ready to go.");
  const QCommandLineOption exitShown("exit-when-shown",
                                     "Print the start-up time and quit once the window is shown.");
  parser.addOption(demo);
  parser.addOption(exitShown);
  parser.process(app);
  FirstPaint firstPaint(sinceStart);
  Gui gui(parser.isSet(demo));
  if (parser.isSet(exitShown)) gui.window().installEventFilter(&firstPaint);
  return QApplication::exec();
}
