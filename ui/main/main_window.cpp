#include "main/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>
#include <QTimer>
#include <QVBoxLayout>

#include "browser/archive_settings.h"
#include "browser/session_browser.h"
#include "browser/session_view.h"
#include "common/language.h"
#include "common/retranslate.h"
#include "recorder/test_lifecycle.h"
#include "report/signing.h"
#include "version/version.h"
#include "wizard/conditions_page.h"
#include "wizard/setup_page.h"
#include "wizard/test_wizard.h"

namespace rb::ui {

namespace {
enum StackPage { StartPage, BrowserPage, ViewPage };

// The database the wizard signs with, so that QA checks against the same trust (the settings may
// have changed since the window opened).
QString labNssDirectory(const LabSettings& lab) {
  return lab.nssDirectory.isEmpty() ? report::defaultNssDirectory() : lab.nssDirectory;
}
}  // namespace

MainWindow::MainWindow(AppSettings& settings, hw::TestLifecycle& test, QWidget* parent)
    : QMainWindow(parent), settings_(settings), test_(test) {
  setObjectName("mainWindow");
  retranslate(this, "windowTitle",
              [this] { setWindowTitle(tr("RollBench — dynamic error of navigation sensors")); });
  setWindowIcon(QIcon(":/icons/rollbench.svg"));
  pages_ = new QStackedWidget;
  browser_ = new SessionBrowser;
  view_ = new SessionView;
  pages_->insertWidget(StartPage, buildStart());
  pages_->insertWidget(BrowserPage, browser_);
  pages_->insertWidget(ViewPage, view_);
  setCentralWidget(pages_);
  connect(browser_, &SessionBrowser::openRequested, this, &MainWindow::openSession);
  connect(browser_, &SessionBrowser::failed, this, &MainWindow::showError);
  connect(browser_, &SessionBrowser::verified, this, [this](const QString& report) {
    QMessageBox::information(this, tr("Verification"), report);
  });
  connect(view_, &SessionView::failed, this, &MainWindow::showError);
  // Only a session that opened goes to Recent; one that failed leaves it.
  connect(view_, &SessionView::loaded, this, [this](const QString& path) {
    settings_.addRecentSession(path);
    refreshRecent();
  });
  connect(view_, &SessionView::openFailed, this, [this](const QString& path) {
    settings_.removeRecentSession(path);
    refreshRecent();
  });
  connect(view_, &SessionView::verified, this,
          [this](bool, const QString& report) { statusBar()->showMessage(report, 10000); });
  buildMenus();
  refreshRecent();
  statusBar()->showMessage(tr("RollBench %1 (git %2)").arg(rb::kVersion, rb::kGitHash));
  restoreGeometry(settings_.windowGeometry());
  if (geometry().width() < 600) resize(1280, 820);
}

MainWindow::~MainWindow() = default;

QWidget* MainWindow::buildStart() {
  auto* page = new QWidget;
  auto* layout = new QVBoxLayout(page);
  auto* title = boundLabel([] {
    return tr(
        "<h2>RollBench</h2><p>Tests the dynamic error of inclinometers, gyro "
        "verticals and other navigation sensors under ship roll reproduced "
        "on a motion stand (Gryazin &amp; Belova, 2023).</p>");
  });
  title->setWordWrap(true);
  auto* newTest = withText(new QPushButton(QIcon(":/icons/rollbench.svg"), QString()),
                           [] { return tr("&New test…"); });
  newTest->setObjectName("newTestButton");
  auto* open = withText(new QPushButton, [] { return tr("&Open session…"); });
  auto* browse = withText(new QPushButton, [] { return tr("Session &browser"); });
  for (QPushButton* b : {newTest, open, browse}) b->setMinimumHeight(44);
  connect(newTest, &QPushButton::clicked, this, &MainWindow::newTest);
  connect(open, &QPushButton::clicked, this, &MainWindow::askOpenSession);
  connect(browse, &QPushButton::clicked, this, &MainWindow::showBrowser);
  recent_ = new QListWidget;
  recent_->setObjectName("recentSessions");
  connect(recent_, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { openSession(item->data(Qt::UserRole).toString()); });
  auto* recentLabel = boundLabel([] { return tr("&Recent sessions"); });
  recentLabel->setBuddy(recent_);
  layout->addWidget(title);
  layout->addWidget(newTest);
  layout->addWidget(open);
  layout->addWidget(browse);
  layout->addWidget(recentLabel);
  layout->addWidget(recent_, 1);
  auto* outer = new QWidget;
  auto* center = new QHBoxLayout(outer);
  center->addStretch(1);
  center->addWidget(page, 2);
  center->addStretch(1);
  return outer;
}

void MainWindow::refreshRecent() {
  recent_->clear();
  if (recentMenu_) recentMenu_->clear();
  for (const QString& path : settings_.recentSessions()) {
    auto* item = new QListWidgetItem(QFileInfo(path).fileName(), recent_);
    item->setData(Qt::UserRole, path);
    item->setToolTip(path);
    if (recentMenu_) {
      recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] { openSession(path); });
    }
  }
  if (recentMenu_) recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

TestWizard* MainWindow::newTest() {
  if (wizard_) {  // one test at a time
    wizard_->show();
    wizard_->raise();
    wizard_->activateWindow();
    statusBar()->showMessage(tr("A test is open; finish or cancel it before a new one."), 10000);
    return wizard_;
  }
  auto* wizard = new TestWizard(test_, settings_.lab(), settings_.sessionFolder(), this);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  wizard->setErrorHandler([wizard](const QString& title, const QString& message) {
    QMessageBox::warning(wizard, title, message);
  });
  QMap<QString, QVariantMap> devices;
  for (const char* id : {"stand/serial", "stand/sim", "sensor/serial", "sensor/sim"}) {
    devices.insert(id, settings_.deviceSettings(id));
  }
  wizard->setupPage()->setDeviceDefaults(devices);
  if (demo_)
    wizard->prefillDemo(demoRecord_);
  else if (!demoRecord_.isEmpty())
    wizard->conditionsPage()->setFieldRecord(demoRecord_);
  connectWizard(wizard);
  wizard->show();
  return wizard;
}

void MainWindow::connectWizard(TestWizard* wizard) {
  wizard_ = wizard;
  connect(wizard, &TestWizard::sessionSaved, this, [this](const QString& path) {
    browser_->archive()->sessionFinished(path, ArchiveSettings::load().pushOnClose);
    settings_.addRecentSession(path);
    refreshRecent();
  });
}

void MainWindow::askOpenSession() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open session"), settings_.sessionFolder(), tr("RollBench sessions (*.rbsession)"));
  if (!path.isEmpty()) openSession(path);
}

void MainWindow::openSession(const QString& path) {
  pages_->setCurrentIndex(ViewPage);
  view_->setNssDirectory(labNssDirectory(settings_.lab()));
  view_->open(path);
  const QString name = QFileInfo(path).fileName();
  retranslate(this, "windowTitle",
              [this, name] { setWindowTitle(tr("RollBench — %1 (read-only)").arg(name)); });
}

void MainWindow::showBrowser() {
  pages_->setCurrentIndex(BrowserPage);
  browser_->setNssDirectory(labNssDirectory(settings_.lab()));
  if (browser_->model()->folder().isEmpty()) browser_->setFolder(settings_.sessionFolder());
}

void MainWindow::showError(const QString& title, const QString& message) {
  QMessageBox::warning(this, title, message);
}

// With a run live, asks first, then closes once the stand has stopped under control.
void MainWindow::closeEvent(QCloseEvent* event) {
  if (wizard_ && wizard_->runLive()) {
    event->ignore();
    if (closingAfterStop_) return;
    closingAfterStop_ = wizard_->stopRunThen(
        TestWizard::StopFor::Close, [this] { QTimer::singleShot(0, this, &QWidget::close); });
    return;
  }
  settings_.setWindowGeometry(saveGeometry());
  QMainWindow::closeEvent(event);
}

}  // namespace rb::ui
