#include "demo/demo_recording.h"

#include <QEventLoop>
#include <QTimer>
#include <algorithm>

#include "drivers/driver_factory.h"
#include "dsp/error.h"
#include "emulator/device_emulator.h"
#include "recorder/stop_signals.h"

namespace rb::cli {

RecordedRun recordOnEmulator(hw::TestLifecycle& test, const hw::DeviceEmulator& emulator,
                             const program::StandProgram& program, double speed,
                             const QString& sensorFormat, session::RunKind kind,
                             const QString& name, const RunWatcher& watcher) {
  hw::RunRequest request;
  request.kind = kind;
  request.name = name;
  request.stand = hw::makeStand(emulator.standPath());
  request.sensor =
      hw::makeSensor(emulator.sensorPath(), sensorFormat, {{"rate", kSensorRate_hz * speed}});
  request.config.program = program;
  request.config.speed = speed;
  request.config.feedbackRate_hz = kFeedbackRate_hz;
  // Record well before RUN: the sensor's dejitter settles on its grid before the motion starts.
  request.config.preRoll_s = kPreRoll_s;
  QEventLoop loop;
  QObject::connect(&test, &hw::TestLifecycle::runFinished, &loop, &QEventLoop::quit);
  hw::StopSignals stopSignals;  // Ctrl-C: the stand stops under control, as in record
  QObject::connect(&stopSignals, &hw::StopSignals::stopRequested, &test,
                   [&](int, const QString& reason) { test.stopRun(reason); });
  QString plannedStop;
  if (watcher)
    QObject::connect(&test, &hw::TestLifecycle::liveData, &loop, [&](const hw::LiveBlockPtr&) {
      if (!plannedStop.isEmpty() || !test.runLive()) return;
      if (auto reason = watcher(test.lastRun())) {
        plannedStop = *reason;
        test.endRunEarly(plannedStop);
      }
    });
  QString refused;
  if (!test.startRun(std::move(request), &refused))
    throw rb::Error("demo: " + refused.toStdString());
  loop.exec();
  // The run record's runStart_s is when RUN went (the recorder's result), not when it was due.
  if (stopSignals.received())
    throw DemoStopped(stopSignals.received(), test.lastRun().result.reason);
  // Let the emulator answer what the closing drivers sent last, before the next run opens.
  QEventLoop settle;
  QTimer::singleShot(200, &settle, &QEventLoop::quit);
  settle.exec();
  const RecordedRun& run = test.lastRun();
  const hw::RecorderResult& result = run.result;
  if (result.outcome != hw::RunOutcome::Completed) {
    QString detail = result.reason;
    for (const auto& e : run.events)
      detail += QString("; %1 at %2 s: %3").arg(e.kind).arg(e.t_s).arg(e.text);
    throw rb::Error("demo: the run '" + program.description + "' did not complete (" +
                    hw::runOutcomeName(result.outcome).toStdString() +
                    "): " + detail.toStdString());
  }
  return run;
}

double standTime_s(const RecordedRun& run) {
  if (run.reference.empty() || run.device.empty()) return 0.0;
  const double first = std::min(run.reference.front().t_s, run.device.front().t_s);
  const double last = std::max(run.reference.back().t_s, run.device.back().t_s);
  return last - first;
}

}  // namespace rb::cli
