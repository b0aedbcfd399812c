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

RunController::RunController(QObject* parent) : QObject(parent) {}

RunController::~RunController() = default;

void RunController::start(const Connections& connections, const program::StandProgram& program,
                          std::unique_ptr<hw::RecordSink> sink) {
  auto stand = makeStandFor(connections);
  auto sensor = makeSensorFor(connections);
  hw::attachSimSensor(*sensor, *stand);
  reference_.clear();
  device_.clear();
  progress_ = {};
  recorder_ = std::make_unique<hw::Recorder>(std::move(stand), std::move(sensor), std::move(sink));
  connect(recorder_.get(), &hw::Recorder::liveData, this, &RunController::onLiveData);
  connect(recorder_.get(), &hw::Recorder::progress, this, [this](const hw::RecorderProgress& p) {
    progress_ = p;
    emit progressed(p);
  });
  connect(recorder_.get(), &hw::Recorder::healthEvent, this, &RunController::health);
  connect(recorder_.get(), &hw::Recorder::finished, this, &RunController::onFinished);
  hw::RecorderConfig config;
  config.program = program;
  config.speed = connections.simulated() ? connections.speed : 1.0;
  config.feedbackRate_hz = connections.feedbackRate_hz;
  recorder_->start(config);
}

void RunController::abort(const QString& reason) {
  if (running()) recorder_->abort(reason);
}

void RunController::onLiveData(const hw::LiveBlockPtr& block) {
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

void RunController::onFinished(const hw::RecorderResult& result) {
  progress_ = result.progress;
  emit finished(result);
}

}  // namespace rb::ui
