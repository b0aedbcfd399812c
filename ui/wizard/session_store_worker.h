#pragma once
// The SessionStore's worker object: owns the SessionWriter on the store's thread. Internal to
// session_store.cpp and session_store_worker.cpp.
#include <QObject>
#include <optional>

#include "recorder/record_sink.h"
#include "session/session_writer.h"

namespace rb::ui {

class SessionStoreWorker : public QObject {
  Q_OBJECT
 public:
  void create(const QString& path, const session::SessionMetadata& metadata);
  // Starts a run; run times t map to session time base + t.
  void beginRun(session::RunKind kind, const QString& name, const QJsonObject& program);
  void appendReference(const std::vector<double>& t, const std::vector<double>& v);
  void appendDevice(const std::vector<double>& t, const std::vector<double>& v);
  void note(const QString& action, const QString& detail);
  void endRun(hw::RunOutcome outcome, const QString& reason);
  qint64 storeAnalysis(const session::NewAnalysis& analysis);
  std::optional<qint64> lastRunId() const { return lastRun_; }
  void close();

 private:
  void append(session::StreamId stream, double& last, const std::vector<double>& t,
              const std::vector<double>& v);

  std::unique_ptr<session::SessionWriter> writer_;
  session::StreamId reference_ = 0, device_ = 0;
  std::optional<qint64> run_, lastRun_;
  double base_s_ = 0.0;    // session time of run time 0
  double cursor_s_ = 0.0;  // latest session time written
  double lastReference_ = -1e300, lastDevice_ = -1e300;
};

}  // namespace rb::ui
