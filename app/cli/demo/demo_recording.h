#pragma once
// One run of the demo: a stand program on the emulator's stand and sensor, through the real
// serial drivers on the emulator's pseudo-terminals, driven by the test's owner (TestLifecycle)
// into the test's session, the samples kept for the fits.
#include <QString>
#include <functional>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "recorder/test_lifecycle.h"

namespace rb::hw {
class DeviceEmulator;
}

namespace rb::cli {

// Device-time rates of the demo's inclinometer output and of the stand's feedback.
inline constexpr double kSensorRate_hz = 50.0;
inline constexpr double kFeedbackRate_hz = 50.0;
inline constexpr double kPreRoll_s = 10.0;  // device seconds recorded before RUN

using RecordedRun = hw::RunRecord;

// A recorded stream as columns: times and the angle `angle(sample)` picks.
template <typename Sample, typename Angle>
std::pair<std::vector<double>, std::vector<double>> sampleColumns(
    const std::vector<Sample>& samples, Angle angle) {
  std::vector<double> t, v;
  t.reserve(samples.size());
  v.reserve(samples.size());
  for (const auto& s : samples) {
    t.push_back(s.t_s);
    v.push_back(angle(s));
  }
  return {std::move(t), std::move(v)};
}

using Columns = std::pair<std::vector<double>, std::vector<double>>;
// The stand's feedback angle (the reference) and the sensor's roll (the device) of a run.
inline Columns referenceColumns(const RecordedRun& run) {
  return sampleColumns(run.reference, [](const hw::FeedbackSample& s) { return s.angle_deg; });
}
inline Columns deviceColumns(const RecordedRun& run) {
  return sampleColumns(run.device, [](const hw::SensorSample& s) { return s.roll_deg; });
}

// A run stopped by SIGINT, SIGTERM or SIGHUP (under control, escalating to ESTOP).
struct DemoStopped : std::runtime_error {
  DemoStopped(int signo, const QString& reason)
      : std::runtime_error(reason.toStdString()), signo(signo) {}
  int signo;
};

// Looks at the run while it is live (after every live block): a reason to stop it under control
// now (an adaptive stop), or nothing.
using RunWatcher = std::function<std::optional<QString>(const RecordedRun& live)>;

// Blocks (running an event loop) until the run ends; throws rb::Error if it does not complete,
// DemoStopped when a signal stopped it. A run the watcher ends early is a planned end
// (TestLifecycle::endRunEarly): "completed" with the watcher's reason when the stand came to rest
// under control, "interrupted" (and refused here) when the stop escalated.
// The test's session must be open: the run is recorded into it as `kind` named `name`.
RecordedRun recordOnEmulator(hw::TestLifecycle& test, const hw::DeviceEmulator& emulator,
                             const program::StandProgram& program, double speed,
                             const QString& sensorFormat, session::RunKind kind,
                             const QString& name, const RunWatcher& watcher = {});

// Device time the stand spent on the run: from its first recorded sample (the pre-roll) to its
// last (after the ramp out or the stop), both streams.
double standTime_s(const RecordedRun& run);

}  // namespace rb::cli
