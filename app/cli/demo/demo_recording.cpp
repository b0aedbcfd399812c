#include "demo/demo_recording.h"

#include <QEventLoop>
#include <QTimer>

#include "drivers/driver_factory.h"
#include "dsp/error.h"
#include "emulator/device_emulator.h"
#include "recorder/recorder.h"
#include "recorder/stop_signals.h"

namespace rb::cli {

void MemorySink::appendReference(const std::vector<hw::FeedbackSample>& s) {
  run_->reference.insert(run_->reference.end(), s.begin(), s.end());
}

void MemorySink::appendDevice(const std::vector<hw::SensorSample>& s) {
  run_->device.insert(run_->device.end(), s.begin(), s.end());
}

void MemorySink::finish(hw::RunOutcome outcome, const QString& reason) {
  run_->outcome = outcome;
  run_->reason = reason;
}

RecordedRun recordOnEmulator(const hw::DeviceEmulator& emulator,
                             const program::StandProgram& program, double speed,
                             const QString& sensorFormat) {
  auto run = std::make_shared<RecordedRun>();
  hw::Recorder recorder(
      hw::makeStand(emulator.standPath()),
      hw::makeSensor(emulator.sensorPath(), sensorFormat, {{"rate", kSensorRate_hz * speed}}),
      std::make_unique<MemorySink>(run));
  QEventLoop loop;
  hw::RecorderResult result;
  QObject::connect(&recorder, &hw::Recorder::finished, &loop, [&](const hw::RecorderResult& r) {
    result = r;  // also says why a run failed before recording began (the sink never saw it)
    loop.quit();
  });
  hw::RecorderConfig config;
  config.program = program;
  config.speed = speed;
  config.feedbackRate_hz = kFeedbackRate_hz;
  // Record well before RUN: the sensor's dejitter settles on its grid before the motion starts.
  config.preRoll_s = kPreRoll_s;
  hw::StopSignals stopSignals;  // Ctrl-C: the stand stops under control, as in record
  QObject::connect(&stopSignals, &hw::StopSignals::stopRequested, &recorder,
                   [&](int, const QString& reason) { recorder.abort(reason); });
  recorder.start(config);
  loop.exec();
  // The header said when RUN was due; the recorder says when it went.
  run->header.runStart_s = result.runStart_s;
  if (stopSignals.received()) throw DemoStopped(stopSignals.received(), result.reason);
  // Let the emulator answer what the closing drivers sent last, before the next run opens.
  QEventLoop settle;
  QTimer::singleShot(200, &settle, &QEventLoop::quit);
  settle.exec();
  if (result.outcome != hw::RunOutcome::Completed) {
    QString detail = result.reason;
    for (const auto& e : run->events)
      detail += QString("; %1 at %2 s: %3").arg(e.kind).arg(e.t_s).arg(e.text);
    throw rb::Error("demo: the run '" + program.description + "' did not complete (" +
                    hw::runOutcomeName(result.outcome).toStdString() +
                    "): " + detail.toStdString());
  }
  return std::move(*run);
}

}  // namespace rb::cli
