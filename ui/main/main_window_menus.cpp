// The main window's menus and settings dialogs.
#include <QActionGroup>
#include <QMenuBar>
#include <QMessageBox>

#include "common/language.h"
#include "main/device_settings_dialog.h"
#include "main/lab_settings_dialog.h"
#include "main/main_window.h"
#include "version/version.h"
#include "wizard/test_wizard.h"

namespace rb::ui {

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New test…"), QKeySequence::New, this, &MainWindow::newTest);
  file->addAction(tr("&Open session…"), QKeySequence::Open, this, &MainWindow::askOpenSession);
  recentMenu_ = file->addMenu(tr("&Recent sessions"));
  file->addAction(tr("Session &browser"), QKeySequence(Qt::CTRL | Qt::Key_B), this,
                  &MainWindow::showBrowser);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
  QMenu* settings = menuBar()->addMenu(tr("&Settings"));
  settings->addAction(tr("&Devices…"), QKeySequence(Qt::CTRL | Qt::Key_D), this,
                      &MainWindow::editDeviceSettings);
  settings->addAction(tr("&Lab…"), QKeySequence(Qt::CTRL | Qt::Key_L), this,
                      &MainWindow::editLabSettings);
  QMenu* language = settings->addMenu(tr("Lan&guage"));
  auto* group = new QActionGroup(this);
  const QString current = settings_.language();
  auto addLanguage = [&](const QString& code, const QString& name) {
    QAction* action = language->addAction(name, this, [this, code] { chooseLanguage(code); });
    action->setCheckable(true);
    action->setChecked(current == code);
    group->addAction(action);
  };
  addLanguage(QString(), tr("Follow the system"));
  for (const QString& code : availableLanguages()) addLanguage(code, languageName(code));
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About RollBench"), this, [this] {
    QMessageBox::about(this, tr("About RollBench"),
                       tr("<p><b>RollBench %1</b> (git %2)</p><p>Measures the dynamic error of "
                          "navigation sensors under ship motion reproduced on a motion stand, by "
                          "the method of D. G. Gryazin and O. O. Belova (2023).</p>")
                           .arg(rb::kVersion, rb::kGitHash));
  });
}

// A live run is stopped first (asked); the open wizard keeps its state across the switch.
void MainWindow::chooseLanguage(const QString& code) {
  if (code == settings_.language()) return;
  auto apply = [this, code] {
    settings_.setLanguage(code);
    emit languageChangeRequested(resolveLanguage(code));
  };
  if (wizard_)
    wizard_->stopRunThen(tr("switch the language"), apply);
  else
    apply();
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
