#include "recorder/session_store.h"

#include "recorder/session_sink.h"
#include "recorder/session_store_worker.h"

namespace rb::hw {

SessionStore::SessionStore(QObject* parent) : QObject(parent) {
  thread_.setObjectName("session store");
  worker_ = new SessionStoreWorker;
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &SessionStoreWorker::failed, this, [this](const QString& reason) {
    failed_ = true;
    emit failed(reason);
  });
  thread_.start();
}

SessionStore::~SessionStore() {
  SessionStoreWorker* worker = worker_;
  QMetaObject::invokeMethod(
      worker, [worker] { worker->close(); }, Qt::BlockingQueuedConnection);
  thread_.quit();
  thread_.wait();
}

template <typename Work>
void SessionStore::post(Work work) {
  QMetaObject::invokeMethod(worker_, std::move(work), Qt::QueuedConnection);
}

void SessionStore::create(const QString& path, const session::SessionMetadata& metadata) {
  path_ = path;
  open_ = true;
  failed_ = false;
  post([this, w = worker_, path, metadata] {
    const QString id = w->create(path, metadata);
    if (id.isEmpty()) {
      QMetaObject::invokeMethod(this, [this] { open_ = false; });
      return;
    }
    QMetaObject::invokeMethod(this, [this, path, id] { emit created(path, id); });
  });
}

void SessionStore::updateMetadata(const session::SessionMetadata& metadata) {
  post([w = worker_, metadata] { w->updateMetadata(metadata); });
}

void SessionStore::storeAnalysis(const session::NewAnalysis& analysis) {
  post([this, w = worker_, analysis] {
    const auto id = w->storeAnalysis(analysis);
    if (id) QMetaObject::invokeMethod(this, [this, id] { emit analysisStored(*id); });
  });
}

void SessionStore::close() {
  if (!open_) return;
  open_ = false;
  post([this, w = worker_, path = path_] {
    w->close();
    QMetaObject::invokeMethod(this, [this, path] { emit closed(path); });
  });
}

void SessionStore::injectFailure(const QString& what) {
  post([w = worker_, what] { w->injectFailure(what); });
}

std::unique_ptr<RecordSink> SessionStore::makeSink(session::RunKind kind, const QString& runName) {
  return std::make_unique<SessionSink>(worker_, kind, runName, path_);
}

std::optional<qint64> SessionStore::lastRunId() const {
  return worker_->lastRunId();
}

}  // namespace rb::hw
