#include "recorder/recorder.h"

#include "dsp/error_reason.h"
#include "recorder/recorder_worker.h"

namespace rb::hw {

QString runOutcomeName(RunOutcome o) {
  switch (o) {
    case RunOutcome::Completed:
      return "completed";
    case RunOutcome::Interrupted:
      return "interrupted";
    case RunOutcome::Failed:
      return "failed";
  }
  return "failed";
}

Recorder::Recorder(std::unique_ptr<Stand> stand, std::unique_ptr<AngleSensor> sensor,
                   std::unique_ptr<RecordSink> sink, QObject* parent)
    : QObject(parent) {
  qRegisterMetaType<RecorderProgress>();
  qRegisterMetaType<LiveBlockPtr>();
  qRegisterMetaType<RunEvent>();
  qRegisterMetaType<RecorderResult>();
  qRegisterMetaType<RecorderConfig>();
  qRegisterMetaType<SensorBlockPtr>();
  qRegisterMetaType<FeedbackBlockPtr>();
  qRegisterMetaType<StandState>();
  qRegisterMetaType<StandStatus>();
  thread_.setObjectName("rollbench-recorder");
  stand->moveToThread(&thread_);
  sensor->moveToThread(&thread_);
  worker_ = new RecorderWorker(std::move(stand), std::move(sensor), std::move(sink));
  worker_->moveToThread(&thread_);
  connect(worker_, &RecorderWorker::progress, this, &Recorder::progress);
  connect(worker_, &RecorderWorker::liveData, this, &Recorder::liveData);
  connect(worker_, &RecorderWorker::healthEvent, this, &Recorder::healthEvent);
  connect(worker_, &RecorderWorker::finished, this, [this](const RecorderResult& r) {
    running_ = false;
    emit finished(r);
  });
  thread_.start();
}

Recorder::~Recorder() {
  RecorderWorker* worker = worker_;
  QMetaObject::invokeMethod(
      worker,
      [worker] {
        worker->shutdown();
        delete worker;  // drivers and sink die on their own thread
      },
      Qt::BlockingQueuedConnection);
  thread_.quit();
  thread_.wait();
}

bool Recorder::isRunning() const {
  return running_;
}

void Recorder::start(const RecorderConfig& config) {
  running_ = true;
  RecorderWorker* worker = worker_;
  // A driver that throws while opening (a bad setting) fails the run with the reason; an
  // exception must not reach the event loop, which would end the process.
  QMetaObject::invokeMethod(
      worker,
      [worker, config] {
        try {
          worker->start(config);
        } catch (const std::exception& e) {
          worker->abort(QString::fromStdString(reasonOnly(e.what())));
        }
      },
      Qt::QueuedConnection);
}

void Recorder::abort(const QString& reason) {
  RecorderWorker* worker = worker_;
  QMetaObject::invokeMethod(
      worker, [worker, reason] { worker->abort(reason); }, Qt::QueuedConnection);
}

void Recorder::endProgram(const QString& reason) {
  RecorderWorker* worker = worker_;
  QMetaObject::invokeMethod(
      worker, [worker, reason] { worker->endProgram(reason); }, Qt::QueuedConnection);
}

}  // namespace rb::hw
