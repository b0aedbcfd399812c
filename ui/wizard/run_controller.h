#pragma once
// One run of the stand with the sensor recording: makes the drivers from the test's connections,
// hands them with a sink to a hw::Recorder (its own worker thread) and turns its live blocks into
// sample chunks for the plots and the live analysis. Every sample seen is kept (as shared,
// immutable chunks) so a page can fit or analyse the run once it has ended.
#include <QObject>
#include <memory>

#include "plots/live_analyzer.h"
#include "recorder/recorder.h"
#include "wizard/test_context.h"

namespace rb::ui {

class RunController : public QObject {
  Q_OBJECT
 public:
  explicit RunController(QObject* parent = nullptr);
  ~RunController() override;

  // Throws rb::Error when a driver cannot be made from the connections' settings.
  void start(const Connections& connections, const program::StandProgram& program,
             std::unique_ptr<hw::RecordSink> sink);
  void abort(const QString& reason);
  bool running() const { return recorder_ && recorder_->isRunning(); }

  const std::vector<ChunkPtr>& reference() const { return reference_; }
  const std::vector<ChunkPtr>& device() const { return device_; }
  const hw::RecorderProgress& lastProgress() const { return progress_; }

 signals:
  void chunks(rb::ui::ChunkPtr reference, rb::ui::ChunkPtr device);
  void progressed(const rb::hw::RecorderProgress& progress);
  void health(const rb::hw::RunEvent& event);
  void finished(const rb::hw::RecorderResult& result);

 private:
  void onLiveData(const hw::LiveBlockPtr& block);
  void onFinished(const hw::RecorderResult& result);

  std::unique_ptr<hw::Recorder> recorder_;
  std::vector<ChunkPtr> reference_, device_;
  hw::RecorderProgress progress_;
};

// The drivers of a test, made from its connections (simulators get the time compression and
// the sensor sits on the simulated stand's motion).
std::unique_ptr<hw::Stand> makeStandFor(const Connections& connections);
std::unique_ptr<hw::AngleSensor> makeSensorFor(const Connections& connections);

}  // namespace rb::ui
