#pragma once
// One run of the demo: a stand program on the emulator's stand and sensor, through the real
// serial drivers on the emulator's pseudo-terminals, recorded by the Recorder into memory.
#include <QString>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "recorder/record_sink.h"

namespace rb::hw {
class DeviceEmulator;
}

namespace rb::cli {

// Device-time rates of the demo's inclinometer output and of the stand's feedback.
inline constexpr double kSensorRate_hz = 50.0;
inline constexpr double kFeedbackRate_hz = 50.0;
inline constexpr double kPreRoll_s = 10.0;  // device seconds recorded before RUN

struct RecordedRun {
  hw::RunHeader header;
  std::vector<hw::FeedbackSample> reference;
  std::vector<hw::SensorSample> device;
  std::vector<hw::RunEvent> events;
  hw::RunOutcome outcome = hw::RunOutcome::Failed;
  QString reason;
};

// A RecordSink that keeps the run in memory. The recorder writes from its worker thread; the
// owner reads only after Recorder::finished, which is delivered after finish() returns.
class MemorySink : public hw::RecordSink {
 public:
  explicit MemorySink(std::shared_ptr<RecordedRun> run) : run_(std::move(run)) {}
  void begin(const hw::RunHeader& header) override { run_->header = header; }
  void appendReference(const std::vector<hw::FeedbackSample>& s) override;
  void appendDevice(const std::vector<hw::SensorSample>& s) override;
  void appendEvent(const hw::RunEvent& event) override { run_->events.push_back(event); }
  void checkpoint() override {}
  void finish(hw::RunOutcome outcome, const QString& reason) override;
  QString location() const override { return QStringLiteral("memory"); }

 private:
  std::shared_ptr<RecordedRun> run_;
};

// A recorded stream as columns: times (shifted by `offset_s`) and the angle `angle(sample)` picks.
template <typename Sample, typename Angle>
std::pair<std::vector<double>, std::vector<double>> sampleColumns(
    const std::vector<Sample>& samples, Angle angle, double offset_s = 0.0) {
  std::vector<double> t, v;
  t.reserve(samples.size());
  v.reserve(samples.size());
  for (const auto& s : samples) {
    t.push_back(offset_s + s.t_s);
    v.push_back(angle(s));
  }
  return {std::move(t), std::move(v)};
}

using Columns = std::pair<std::vector<double>, std::vector<double>>;
// The stand's feedback angle (the reference) and the sensor's roll (the device) of a run.
inline Columns referenceColumns(const RecordedRun& run, double offset_s = 0.0) {
  return sampleColumns(
      run.reference, [](const hw::FeedbackSample& s) { return s.angle_deg; }, offset_s);
}
inline Columns deviceColumns(const RecordedRun& run, double offset_s = 0.0) {
  return sampleColumns(
      run.device, [](const hw::SensorSample& s) { return s.roll_deg; }, offset_s);
}

// A run stopped by SIGINT, SIGTERM or SIGHUP (under control, escalating to ESTOP).
struct DemoStopped : std::runtime_error {
  DemoStopped(int signo, const QString& reason)
      : std::runtime_error(reason.toStdString()), signo(signo) {}
  int signo;
};

// Blocks (running an event loop) until the run ends; throws rb::Error if it does not complete,
// DemoStopped when a signal stopped it.
RecordedRun recordOnEmulator(const hw::DeviceEmulator& emulator,
                             const program::StandProgram& program, double speed,
                             const QString& sensorFormat);

}  // namespace rb::cli
