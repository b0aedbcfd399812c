// The main window's menus and settings dialogs.
#include <QActionGroup>
#include <QMenuBar>
#include <QMessageBox>

#include "common/language.h"
#include "common/retranslate.h"
#include "main/device_settings_dialog.h"
#include "main/lab_settings_dialog.h"
#include "main/main_window.h"
#include "version/version.h"
#include "wizard/test_wizard.h"

namespace rb::ui {

void MainWindow::buildMenus() {
  // Each menu and action keeps its text bound to the language (common/retranslate.h).
  auto menu = [](QMenu* parent, std::function<QString()> title) {
    QMenu* m = parent->addMenu(QString());
    bindTitle(m, std::move(title));
    return m;
  };
  QMenu* file = menuBar()->addMenu(QString());
  bindTitle(file, [] { return tr("&File"); });
  bindText(file->addAction(QString(), QKeySequence::New, this, &MainWindow::newTest),
           [] { return tr("&New test…"); });
  bindText(file->addAction(QString(), QKeySequence::Open, this, &MainWindow::askOpenSession),
           [] { return tr("&Open session…"); });
  recentMenu_ = menu(file, [] { return tr("&Recent sessions"); });
  bindText(file->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_B), this,
                           &MainWindow::showBrowser),
           [] { return tr("Session &browser"); });
  file->addSeparator();
  bindText(file->addAction(QString(), QKeySequence::Quit, this, &QWidget::close),
           [] { return tr("&Quit"); });
  QMenu* settings = menuBar()->addMenu(QString());
  bindTitle(settings, [] { return tr("&Settings"); });
  bindText(settings->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_D), this,
                               &MainWindow::editDeviceSettings),
           [] { return tr("&Devices…"); });
  bindText(settings->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_L), this,
                               &MainWindow::editLabSettings),
           [] { return tr("&Lab…"); });
  QMenu* language = menu(settings, [] { return tr("Lan&guage"); });
  auto* group = new QActionGroup(this);
  const QString current = settings_.language();
  auto addLanguage = [&](const QString& code, std::function<QString()> name) {
    QAction* action = language->addAction(QString(), this, [this, code] { chooseLanguage(code); });
    bindText(action, std::move(name));
    action->setCheckable(true);
    action->setChecked(current == code);
    group->addAction(action);
  };
  addLanguage(QString(), [] { return tr("Follow the system"); });
  for (const QString& code : availableLanguages())
    addLanguage(code, [code] { return languageName(code); });
  QMenu* help = menuBar()->addMenu(QString());
  bindTitle(help, [] { return tr("&Help"); });
  QAction* about = help->addAction(QString(), this, [this] {
    QMessageBox::about(this, tr("About RollBench"),
                       tr("<p><b>RollBench %1</b> (git %2)</p><p>Measures the dynamic error of "
                          "navigation sensors under ship motion reproduced on a motion stand, by "
                          "the method of D. G. Gryazin and O. O. Belova (2023).</p>")
                           .arg(rb::kVersion, rb::kGitHash));
  });
  about->setText(tr("&About RollBench"));
}

// The windows retranslate in place (the wizard keeps its state and a live run goes on), so a
// switch needs no stop.
void MainWindow::chooseLanguage(const QString& code) {
  if (code == settings_.language()) return;
  settings_.setLanguage(code);
  emit languageChangeRequested(resolveLanguage(code));
}

void MainWindow::editLabSettings() {
  LabSettingsDialog dialog(settings_.lab(), settings_.sessionFolder(), this);
  if (dialog.exec() != QDialog::Accepted) return;
  settings_.setLab(dialog.lab());
  settings_.setSessionFolder(dialog.sessionFolder());
}

void MainWindow::editDeviceSettings() {
  DeviceSettingsDialog dialog(settings_, this);
  dialog.exec();
}

}  // namespace rb::ui
