#pragma once
// The main window: start a new test (the wizard), open a session for QA review (read-only),
// recent sessions, the session browser, device settings generated from the drivers' own
// descriptions (with "test connection"), lab settings, the language; keyboard shortcuts for all
// of it. Remembers its geometry and state in QSettings.
#include <QListWidget>
#include <QMainWindow>
#include <QPointer>
#include <QStackedWidget>

#include "common/app_settings.h"

namespace rb::ui {}  // namespace rb::ui
namespace rb::hw {
class TestLifecycle;
}
namespace rb::ui {

class SessionBrowser;
class SessionView;
class TestWizard;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  // `test` is the owner of the test's devices, threads and session (one test at a time).
  MainWindow(AppSettings& settings, hw::TestLifecycle& test, QWidget* parent = nullptr);
  ~MainWindow() override;

  // The field record a new test starts from; with `demo`, the whole setup is prefilled too
  // (simulated stand and inclinometer, a sample item), like `rollbench-cli demo`.
  void setDemo(const QString& fieldRecord, bool demo) {
    demoRecord_ = fieldRecord;
    demo_ = demo;
  }
  // The test wizard; while a test is open, shows it again instead of opening a second one.
  TestWizard* newTest();
  TestWizard* wizard() const { return wizard_; }
  void openSession(const QString& path);
  void showBrowser();
  SessionBrowser* browser() const { return browser_; }
  SessionView* sessionView() const { return view_; }
  QListWidget* recentList() const { return recent_; }

 signals:
  // The composition root installs the language; the open windows retranslate in place.
  void languageChangeRequested(const QString& code);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();
  QWidget* buildStart();
  void refreshRecent();
  void editLabSettings();
  void editDeviceSettings();
  void chooseLanguage(const QString& code);
  void connectWizard(TestWizard* wizard);
  void showError(const QString& title, const QString& message);
  void askOpenSession();

  AppSettings& settings_;
  hw::TestLifecycle& test_;
  QPointer<TestWizard> wizard_;
  bool closingAfterStop_ = false;
  QStackedWidget* pages_;
  QListWidget* recent_;
  QMenu* recentMenu_ = nullptr;
  SessionBrowser* browser_;
  SessionView* view_;
  QString demoRecord_;
  bool demo_ = false;
};

}  // namespace rb::ui
