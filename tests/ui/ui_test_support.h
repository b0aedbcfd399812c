#pragma once
// Shared by the GUI tests: isolated settings, the demo record, and driving the wizard quickly
// to a page on the simulators in compressed time.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "recorder/test_lifecycle.h"
#include "wizard/conditions_page.h"
#include "wizard/linearity_page.h"
#include "wizard/program_page.h"
#include "wizard/recording_page.h"
#include "wizard/rest_page.h"
#include "wizard/results_page.h"
#include "wizard/setup_page.h"
#include "wizard/test_wizard.h"

namespace rb::test {

inline QString demoRecordPath() {
  return QStringLiteral(ROLLBENCH_SOURCE_DIR "/resources/data/LMG1903_seapath_roll.csv");
}

// Settings and standard paths under a temporary folder, never the user's.
inline void isolateSettings(const QTemporaryDir& dir) {
  QStandardPaths::setTestModeEnabled(true);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.filePath("settings"));
}

// Collects the errors a wizard would show in message boxes.
struct ErrorLog {
  QStringList messages;
  ui::TestWizard::ErrorHandler handler() {
    return [this](const QString& title, const QString& message) {
      messages << title + ": " + message;
    };
  }
};

// A wizard on its own test lifecycle (the simulators), its errors collected, shown.
struct ShownWizard {
  hw::TestLifecycle test;
  ui::TestWizard wizard;
  ErrorLog errors;
  explicit ShownWizard(const QString& sessionFolder) : wizard(test, {}, sessionFolder) {
    wizard.setErrorHandler(errors.handler());
    wizard.show();
  }
};

template <typename T>
T* child(QWidget* parent, const char* name) {
  T* widget = parent->findChild<T*>(QString::fromLatin1(name));
  if (!widget) qFatal("no child widget '%s'", name);
  return widget;
}

// Fills setup with the demo on simulators at `speed`×, sensor at `rate_hz` (and the simulated
// sensor `preset`, if given); goes to conditions.
inline bool passSetup(ui::TestWizard& wizard, double speed, double rate_hz,
                      const char* preset = nullptr) {
  wizard.prefillDemo(demoRecordPath());
  if (preset)
    child<QComboBox>(wizard.setupPage(), "sensorPreset")
        ->setCurrentText(QString::fromLatin1(preset));
  child<QDoubleSpinBox>(wizard.setupPage(), "speed")->setValue(speed);
  child<QDoubleSpinBox>(wizard.setupPage(), "sensorRate")->setValue(rate_hz);
  wizard.next();  // the session file is created on the store's thread, then the wizard moves on
  return QTest::qWaitFor([&] { return wizard.currentId() == ui::TestWizard::Conditions; }, 10000);
}

// Computes the field record's spectrum and goes to the program page with a short program.
inline bool passConditions(ui::TestWizard& wizard, double programDuration_s, int harmonics) {
  wizard.conditionsPage()->compute();
  if (!QTest::qWaitFor([&] { return wizard.conditionsPage()->isComplete(); }, 30000)) return false;
  wizard.programPage()->setDuration(programDuration_s);
  wizard.programPage()->setHarmonics(harmonics);
  wizard.next();
  if (!QTest::qWaitFor([&] { return wizard.programPage()->isComplete(); }, 60000)) return false;
  return wizard.currentId() == ui::TestWizard::Program;
}

// From the program page over the sensor-at-rest step, skipped, to the linearity page.
inline bool passRest(ui::TestWizard& wizard) {
  wizard.next();
  if (wizard.currentId() != ui::TestWizard::Rest) return false;
  wizard.restPage()->setSkipped(true);
  wizard.next();
  return wizard.currentId() == ui::TestWizard::Linearity;
}

// The operator's answers to the wizard's questions, and how often it asked.
struct Answers {
  bool yes = true;
  int asked = 0;
  ui::TestWizard::Question question() {
    return [this](const QString&, const QString&) {
      ++asked;
      return yes;
    };
  }
};

// Setup and conditions done, linearity skipped: on the recording page with a long program.
inline bool reachRecording(ui::TestWizard& wizard) {
  if (!passSetup(wizard, 10, 50)) return false;
  if (!passConditions(wizard, 1200, 24)) return false;
  if (!passRest(wizard)) return false;
  wizard.linearityPage()->setSkipped(true);
  wizard.next();
  return wizard.currentId() == ui::TestWizard::Recording;
}

// The recording started and moving: some seconds of feedback have arrived.
inline bool recordingMoving(ui::TestWizard& wizard, hw::TestLifecycle& test) {
  wizard.recordingPage()->start();
  return QTest::qWaitFor([&] { return test.lastRun().reference.size() > 300; }, 60000);
}

}  // namespace rb::test
