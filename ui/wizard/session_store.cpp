#include "wizard/session_store.h"

#include <QJsonObject>
#include <exception>

#include "json/program_json.h"
#include "wizard/session_store_worker.h"

namespace rb::ui {

namespace {

// Runs `work` on the worker's thread and waits; an exception thrown there is rethrown here.
template <typename Work>
void runOn(QObject* worker, Work work) {
  std::exception_ptr failure;
  QMetaObject::invokeMethod(
      worker,
      [&] {
        try {
          work();
        } catch (...) {
          failure = std::current_exception();
        }
      },
      Qt::BlockingQueuedConnection);
  if (failure) std::rethrow_exception(failure);
}

// A Recorder's sink: forwards each call to the store's thread, queued (never waits on disk).
class StoreSink : public hw::RecordSink {
 public:
  StoreSink(SessionStoreWorker* worker, session::RunKind kind, QString name, QString path)
      : worker_(worker), kind_(kind), name_(std::move(name)), path_(std::move(path)) {}

  void begin(const hw::RunHeader& header) override {
    const QJsonObject program = json::programToJson(header.program);
    post([w = worker_, k = kind_, n = name_, program] { w->beginRun(k, n, program); });
    const QString detail = header.standDescription + " / " + header.sensorDescription;
    post([w = worker_, n = name_, detail] { w->note("run " + n, detail); });
  }
  void appendReference(const std::vector<hw::FeedbackSample>& samples) override {
    std::vector<double> t, v;
    for (const auto& s : samples) t.push_back(s.t_s), v.push_back(s.angle_deg);
    post([w = worker_, t = std::move(t), v = std::move(v)] { w->appendReference(t, v); });
  }
  void appendDevice(const std::vector<hw::SensorSample>& samples) override {
    std::vector<double> t, v;
    for (const auto& s : samples) t.push_back(s.t_s), v.push_back(s.roll_deg);
    post([w = worker_, t = std::move(t), v = std::move(v)] { w->appendDevice(t, v); });
  }
  void appendEvent(const hw::RunEvent& event) override {
    const QString detail = QString("t = %1 s: %2").arg(event.t_s, 0, 'f', 2).arg(event.text);
    post([w = worker_, k = event.kind, detail] { w->note(k, detail); });
  }
  void checkpoint() override {}  // the writer commits on its own timer, at most 50 ms apart
  void finish(hw::RunOutcome outcome, const QString& reason) override {
    // Waits, so that the run is closed in the file before the recorder reports its end.
    runOn(worker_, [w = worker_, outcome, reason] { w->endRun(outcome, reason); });
  }
  QString location() const override { return path_; }

 private:
  template <typename F>
  void post(F f) {
    QMetaObject::invokeMethod(worker_, std::move(f), Qt::QueuedConnection);
  }
  SessionStoreWorker* worker_;
  session::RunKind kind_;
  QString name_, path_;
};

}  // namespace

SessionStore::SessionStore(QObject* parent) : QObject(parent) {
  thread_.setObjectName("session store");
  worker_ = new SessionStoreWorker;
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_.start();
}

SessionStore::~SessionStore() {
  close();
  thread_.quit();
  thread_.wait();
}

void SessionStore::create(const QString& path, const session::SessionMetadata& metadata) {
  runOn(worker_, [this, &path, &metadata] { worker_->create(path, metadata); });
  path_ = path;
  open_ = true;
}

std::unique_ptr<hw::RecordSink> SessionStore::makeSink(session::RunKind kind,
                                                       const QString& runName) {
  return std::make_unique<StoreSink>(worker_, kind, runName, path_);
}

qint64 SessionStore::storeAnalysis(const session::NewAnalysis& analysis) {
  qint64 id = 0;
  runOn(worker_, [&] { id = worker_->storeAnalysis(analysis); });
  return id;
}

std::optional<qint64> SessionStore::lastRunId() const {
  std::optional<qint64> id;
  runOn(worker_, [&] { id = worker_->lastRunId(); });
  return id;
}

void SessionStore::close() {
  if (!open_) return;
  runOn(worker_, [this] { worker_->close(); });
  open_ = false;
}

}  // namespace rb::ui
