#include "recorder/session_sink.h"

#include "json/program_json.h"
#include "session/session_writer.h"

namespace rb::hw {

SessionSink::SessionSink(QString path, session::SessionMetadata metadata)
    : path_(std::move(path)),
      metadata_(std::move(metadata)),
      claim_(session::LiveLock::claimNew(path_)) {}

SessionSink::~SessionSink() {
  if (writer_) writer_->close();
  claim_.releaseAndRemoveIfEmpty();
}

void SessionSink::begin(const RunHeader& h) {
  if (metadata_.stand.model.isEmpty())
    metadata_.stand.model = h.standIdentity.vendor + " " + h.standIdentity.model;
  if (metadata_.stand.serial.isEmpty()) metadata_.stand.serial = h.standIdentity.serial;
  writer_ = session::SessionWriter::create(std::move(claim_), metadata_);
  using session::StreamRole;
  stand_ = writer_->addStream(
      {"stand", StreamRole::Reference, "deg", h.standDescription, h.feedbackRate_hz});
  sensor_ = writer_->addStream(
      {"sensor", StreamRole::Device, "deg", h.sensorDescription, h.sensorRate_hz});
  QJsonObject program = json::programToJson(h.program);
  run_ = writer_->beginRun(session::RunKind::Dynamic, "dynamic", program, h.runStart_s);
  writer_->audit("record", QString("stand %1; sensor %2; speed %3")
                               .arg(h.standDescription, h.sensorDescription)
                               .arg(h.speed));
}

void SessionSink::appendReference(const std::vector<FeedbackSample>& samples) {
  std::vector<double> t, v;
  for (const auto& s : samples) t.push_back(s.t_s), v.push_back(s.angle_deg);
  if (!t.empty()) last_s_ = std::max(last_s_, t.back());
  writer_->append(stand_, t, v);
}

void SessionSink::appendDevice(const std::vector<SensorSample>& samples) {
  std::vector<double> t, v;
  for (const auto& s : samples) t.push_back(s.t_s), v.push_back(s.roll_deg);
  if (!t.empty()) last_s_ = std::max(last_s_, t.back());
  writer_->append(sensor_, t, v);
}

void SessionSink::appendEvent(const RunEvent& e) {
  writer_->audit("event", QString("%1 s %2: %3").arg(e.t_s, 0, 'f', 3).arg(e.kind, e.text));
}

void SessionSink::checkpoint() {
  writer_->poll();
}

void SessionSink::finish(RunOutcome outcome, const QString& reason) {
  const auto status = outcome == RunOutcome::Completed     ? session::RunStatus::Completed
                      : outcome == RunOutcome::Interrupted ? session::RunStatus::Interrupted
                                                           : session::RunStatus::Failed;
  writer_->endRun(run_, status, last_s_, reason);
  writer_->close();
}

}  // namespace rb::hw
