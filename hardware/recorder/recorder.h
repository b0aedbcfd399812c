#pragma once
// The recorder runs a test end to end: opens the stand and the sensor, checks and uploads the
// program, starts the feedback and the sensor streams, runs the program and journals both streams
// into a RecordSink. It watches health: a silent sensor, too many bad frames, a lost link or the
// stand's limit and fault events are faults; lost feedback lines are noted; both streams' rates
// are only measured, for the progress display. A fault makes the stand do a controlled stop and
// the data stays recorded (outcome Interrupted).
// Everything happens on the recorder's own worker thread; the owner's thread only gets signals:
// progress and immutable live-data blocks at most 25 times a second.
#include <QObject>
#include <QThread>
#include <atomic>
#include <memory>

#include "drivers/angle_sensor.h"
#include "drivers/stand.h"
#include "recorder/record_sink.h"

namespace rb::hw {

struct RecorderConfig {
  program::StandProgram program;
  double speed = 1.0;            // device time runs this much faster than the host (emulator, sims)
  double feedbackRate_hz = 100.0;
  double preRoll_s = 0.5;        // recording before RUN, device time
  double sensorTimeout_s = 0.15; // no frame for this long (device time, >= 3 periods used): fault
  double stopTimeout_s = 5.0;    // wait for the stand to reach rest after a stop, device time
  double maxBadFrameShare = 0.05;  // more bad frames than this (after 100 frames): fault
};

struct RecorderProgress {
  QString phase;  // "opening", "uploading", "pre-roll", "running", "stopping", "done"
  double runTime_s = 0.0, duration_s = 0.0;
  std::uint64_t deviceSamples = 0, referenceSamples = 0;
  SensorCounters sensor;
  std::uint64_t feedbackGaps = 0;
  double deviceRate_hz = 0.0, referenceRate_hz = 0.0;  // measured, device time
  double lastReference_deg = 0.0, lastDevice_deg = 0.0;
};

// For the UI: samples since the previous block, times in run seconds.
struct LiveBlock {
  double created_s = 0.0;  // host clock
  std::vector<FeedbackSample> reference;
  std::vector<SensorSample> device;
  RecorderProgress progress;
};
using LiveBlockPtr = std::shared_ptr<const LiveBlock>;

struct RecorderResult {
  RunOutcome outcome = RunOutcome::Failed;
  QString reason;  // empty when completed
  RecorderProgress progress;
  QString location;
};

class RecorderWorker;

class Recorder : public QObject {
  Q_OBJECT
 public:
  // Takes the drivers and the sink; they move to the worker thread (drivers must have no parent).
  Recorder(std::unique_ptr<Stand> stand, std::unique_ptr<AngleSensor> sensor,
           std::unique_ptr<RecordSink> sink, QObject* parent = nullptr);
  ~Recorder() override;  // aborts a running test and joins the thread
  bool isRunning() const;

 public slots:
  void start(const rb::hw::RecorderConfig& config);
  void abort(const QString& reason = "aborted by the operator");  // controlled stop, Interrupted

 signals:
  void progress(const rb::hw::RecorderProgress& progress);
  void liveData(rb::hw::LiveBlockPtr block);
  void healthEvent(const rb::hw::RunEvent& event);
  void finished(const rb::hw::RecorderResult& result);

 private:
  QThread thread_;
  RecorderWorker* worker_ = nullptr;
  std::atomic<bool> running_{false};
};

}  // namespace rb::hw

Q_DECLARE_METATYPE(rb::hw::RecorderConfig)
Q_DECLARE_METATYPE(rb::hw::RecorderProgress)
Q_DECLARE_METATYPE(rb::hw::LiveBlockPtr)
Q_DECLARE_METATYPE(rb::hw::RunEvent)
Q_DECLARE_METATYPE(rb::hw::RecorderResult)
