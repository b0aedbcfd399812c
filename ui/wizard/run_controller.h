#pragma once
// A page's view of its runs: starts a run of the stand through the test's owner
// (hw::TestLifecycle, which holds the recorder, its thread and the session) and turns the live
// blocks of the page's own runs into sample chunks for the plots and the live analysis. Every
// sample seen is kept (as shared, immutable chunks) so a page can fit or analyse the run once it
// has ended. Made once per page; it owns no thread and is never deleted by its own signals.
#include <QObject>
#include <memory>

#include "plots/live_analyzer.h"
#include "recorder/test_lifecycle.h"
#include "wizard/test_context.h"

namespace rb::ui {

class RunController : public QObject {
  Q_OBJECT
 public:
  explicit RunController(hw::TestLifecycle& test, QObject* parent = nullptr);

  // Starts a run into the test's session. Returns false with the reason in `why` when the owner
  // refuses it (another run is live, or the session is not open). Throws rb::Error when a driver
  // cannot be made from the connections' settings.
  bool start(const Connections& connections, const program::StandProgram& program,
             session::RunKind kind, const QString& name, QString* why);
  // A controlled stop of this page's run, if it is the live one.
  void abort(const QString& reason);
  bool running() const { return mine_ && test_.runLive(); }
  // The run's id in the session once it has ended there.
  std::optional<qint64> runId() const { return mine_ ? test_.lastRun().runId : std::nullopt; }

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

  hw::TestLifecycle& test_;
  std::vector<ChunkPtr> reference_, device_;
  hw::RecorderProgress progress_;
  bool mine_ = false;  // the owner's live (or last) run was started here
  bool starting_ = false;
};

// The drivers of a test, made from its connections (simulators get the time compression and
// the sensor sits on the simulated stand's motion).
std::unique_ptr<hw::Stand> makeStandFor(const Connections& connections);
std::unique_ptr<hw::AngleSensor> makeSensorFor(const Connections& connections);

}  // namespace rb::ui
