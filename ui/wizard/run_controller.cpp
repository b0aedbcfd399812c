#include "wizard/run_controller.h"

#include "drivers/driver_factory.h"

namespace rb::ui {

namespace {

QVariantMap withSpeed(QVariantMap settings, const QString& where, double speed) {
  if (where == "sim") settings["speed"] = speed;
  return settings;
}

}  // namespace

std::unique_ptr<hw::Stand> makeStandFor(const Connections& c) {
  return hw::makeStand(c.stand, withSpeed(c.standSettings, c.stand, c.speed));
}

std::unique_ptr<hw::AngleSensor> makeSensorFor(const Connections& c) {
  return hw::makeSensor(c.sensor, c.sensorFormat, withSpeed(c.sensorSettings, c.sensor, c.speed));
}

RunController::RunController(hw::TestLifecycle& test, QObject* parent)
    : QObject(parent), test_(test) {
  connect(&test_, &hw::TestLifecycle::liveData, this, &RunController::onLiveData);
  connect(&test_, &hw::TestLifecycle::progress, this, [this](const hw::RecorderProgress& p) {
    if (!mine_) return;
    progress_ = p;
    emit progressed(p);
  });
  connect(&test_, &hw::TestLifecycle::healthEvent, this, [this](const hw::RunEvent& e) {
    if (mine_) emit health(e);
  });
  connect(&test_, &hw::TestLifecycle::runFinished, this, [this](const hw::RecorderResult& r) {
    if (!mine_) return;
    progress_ = r.progress;
    emit finished(r);
  });
  // Another page's run starting makes this page's results history.
  connect(&test_, &hw::TestLifecycle::liveChanged, this, [this](bool live) {
    if (live && !starting_) mine_ = false;
  });
}

bool RunController::start(const Connections& connections, const program::StandProgram& program,
                          session::RunKind kind, const QString& name, QString* why) {
  hw::RunRequest request;
  request.kind = kind;
  request.name = name;
  request.stand = makeStandFor(connections);
  request.sensor = makeSensorFor(connections);
  hw::attachSimSensor(*request.sensor, *request.stand);
  request.config.program = program;
  request.config.speed = connections.simulated() ? connections.speed : 1.0;
  request.config.feedbackRate_hz = connections.feedbackRate_hz;
  if (test_.runLive()) {  // refused before this page forgets its own last run
    if (why) *why = tr("another run is live");
    return false;
  }
  reference_.clear();
  device_.clear();
  progress_ = {};
  starting_ = true;
  mine_ = test_.startRun(std::move(request), why);
  starting_ = false;
  return mine_;
}

void RunController::abort(const QString& reason) {
  if (running()) test_.stopRun(reason);
}

void RunController::onLiveData(const hw::LiveBlockPtr& block) {
  if (!mine_) return;
  auto reference = std::make_shared<SampleChunk>();
  for (const auto& s : block->reference) {
    reference->time_s.push_back(s.t_s);
    reference->value.push_back(s.angle_deg);
  }
  auto device = std::make_shared<SampleChunk>();
  for (const auto& s : block->device) {
    device->time_s.push_back(s.t_s);
    device->value.push_back(s.roll_deg);
  }
  if (!reference->value.empty()) reference_.push_back(reference);
  if (!device->value.empty()) device_.push_back(device);
  progress_ = block->progress;
  emit chunks(reference, device);
  emit progressed(block->progress);
}

}  // namespace rb::ui
