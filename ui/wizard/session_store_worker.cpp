#include "wizard/session_store_worker.h"

#include <cmath>

namespace rb::ui {

namespace {

// Room between runs on the session's time line, and for a recorder's pre-roll before RUN.
constexpr double kRunGap_s = 5.0;
constexpr double kPreRollRoom_s = 5.0;

session::RunStatus statusOf(hw::RunOutcome outcome) {
  switch (outcome) {
    case hw::RunOutcome::Completed:
      return session::RunStatus::Completed;
    case hw::RunOutcome::Interrupted:
      return session::RunStatus::Interrupted;
    case hw::RunOutcome::Failed:
      break;
  }
  return session::RunStatus::Failed;
}

}  // namespace

void SessionStoreWorker::create(const QString& path, const session::SessionMetadata& metadata) {
  writer_ = session::SessionWriter::create(path, metadata);
  reference_ = writer_->addStream(
      {"stand", session::StreamRole::Reference, "deg", "stand feedback (encoder angle)", 0.0});
  device_ = writer_->addStream(
      {"sensor", session::StreamRole::Device, "deg", "device under test (roll)", 0.0});
}

void SessionStoreWorker::beginRun(session::RunKind kind, const QString& name,
                                  const QJsonObject& program) {
  if (!writer_) return;
  base_s_ = cursor_s_ + kRunGap_s + kPreRollRoom_s;
  run_ = writer_->beginRun(kind, name, program, base_s_);
}

void SessionStoreWorker::append(session::StreamId stream, double& last,
                                const std::vector<double>& t, const std::vector<double>& v) {
  if (!writer_ || !run_ || writer_->failed()) return;
  std::vector<double> times, values;
  times.reserve(t.size());
  values.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double s = base_s_ + t[i];
    // A repeated or out-of-order time stamp cannot be stored; the stream stays increasing.
    if (!std::isfinite(s) || s <= last || !std::isfinite(v[i])) continue;
    times.push_back(s);
    values.push_back(v[i]);
    last = s;
  }
  if (times.empty()) return;
  cursor_s_ = std::max(cursor_s_, times.back());
  writer_->append(stream, times, values);
}

void SessionStoreWorker::appendReference(const std::vector<double>& t,
                                         const std::vector<double>& v) {
  append(reference_, lastReference_, t, v);
}

void SessionStoreWorker::appendDevice(const std::vector<double>& t, const std::vector<double>& v) {
  append(device_, lastDevice_, t, v);
}

void SessionStoreWorker::note(const QString& action, const QString& detail) {
  if (writer_ && !writer_->failed()) writer_->audit(action, detail);
}

void SessionStoreWorker::endRun(hw::RunOutcome outcome, const QString& reason) {
  if (!writer_ || !run_) return;
  writer_->endRun(*run_, statusOf(outcome), std::max(cursor_s_, base_s_), reason);
  writer_->flush();
  lastRun_ = run_;
  run_.reset();
}

qint64 SessionStoreWorker::storeAnalysis(const session::NewAnalysis& analysis) {
  if (!writer_) throw session::SessionError("SessionStore: no session is open");
  const qint64 id = writer_->storeAnalysis(analysis);
  writer_->flush();
  return id;
}

void SessionStoreWorker::close() {
  if (!writer_) return;
  writer_->close();
  writer_.reset();
}

}  // namespace rb::ui
