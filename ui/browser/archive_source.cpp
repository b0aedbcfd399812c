#include "browser/archive_source.h"

#include <QDir>
#include <QFile>
#include <QStandardPaths>

#include "common/background.h"

namespace rb::ui {

using namespace rb::archive;

ArchiveSource::ArchiveSource(QString queueFolder, QObject* parent)
    : QObject(parent), queue_(queueFolder.isEmpty() ? OfflineQueue::defaultFolder() : queueFolder) {
  retry_.setInterval(60000);
  connect(&retry_, &QTimer::timeout, this, &ArchiveSource::drain);
  if (queue_.waiting() > 0) retry_.start();  // pushes left from an earlier run
}

void ArchiveSource::list(const ListFilter& filter) {
  const QString url = url_;
  runInBackground(
      this,
      [url, filter] {
        ArchiveConnection c(url);
        return listSessions(c, filter);
      },
      [this](std::vector<ArchivedSession> rows) { emit listed(rows); },
      [this](const QString& e) { emit failed(tr("Archive"), e); });
}

QString ArchiveSource::tempFolder() {
  if (tempFolder_.isEmpty()) {
    tempFolder_ =
        QDir(QStandardPaths::writableLocation(QStandardPaths::TempLocation))
            .filePath(
                QStringLiteral("rollbench-archive-%1").arg(QCoreApplication::applicationPid()));
    QDir().mkpath(tempFolder_);
  }
  return tempFolder_;
}

void ArchiveSource::pull(qint64 id) {
  const QString url = url_;
  const QString out = QDir(tempFolder()).filePath(QStringLiteral("archive-%1.rbsession").arg(id));
  runInBackground(
      this,
      [url, id, out] {
        if (!QFile::exists(out)) {  // a file pulled before is the same bytes (SHA-256 checked)
          ArchiveConnection c(url);
          pullSession(c, id, out);
          QFile::setPermissions(out, QFileDevice::ReadOwner | QFileDevice::ReadGroup);
        }
        return out;
      },
      [this, id](const QString& path) { emit pulled(id, path); },
      [this](const QString& e) { emit failed(tr("Archive"), e); });
}

void ArchiveSource::trend(const QString& model) {
  const QString url = url_;
  runInBackground(
      this,
      [url, model] {
        ArchiveConnection c(url);
        return modelTrend(c, model);
      },
      [this](Trend t) { emit trended(t); },
      [this](const QString& e) { emit failed(tr("Archive trend"), e); });
}

void ArchiveSource::push(const QString& sessionPath) {
  OfflineQueue* queue = &queue_;
  runInBackground(
      this, [queue, sessionPath] { return queue->enqueue(sessionPath); },
      [this](const OfflineQueue::Entry&) {
        emit queueChanged(queue_.waiting(), lastError_);
        drain();
      },
      [this](const QString& e) { emit failed(tr("Archive queue"), e); });
}

void ArchiveSource::sessionFinished(const QString& sessionPath, bool pushOnClose) {
  if (pushOnClose && !url_.isEmpty()) push(sessionPath);
}

void ArchiveSource::drain() {
  if (draining_) {
    drainAgain_ = true;
    return;
  }
  if (url_.isEmpty()) {
    lastError_ = tr("no archive connection is set (Archive settings)");
    emit queueChanged(queue_.waiting(), lastError_);
    return;
  }
  draining_ = true;
  OfflineQueue* queue = &queue_;
  const QString url = url_;
  runInBackground(
      this, [queue, url] { return queue->drain(url); },
      [this](OfflineQueue::DrainReport report) {
        draining_ = false;
        lastError_ = report.reachable ? QString() : report.error;
        for (const PushResult& r : report.results) emit pushed(r);
        const int waiting = queue_.waiting();
        if (waiting > 0)
          retry_.start();
        else
          retry_.stop();
        emit queueChanged(waiting, lastError_);
        if (std::exchange(drainAgain_, false)) drain();
      },
      [this](const QString& e) {
        draining_ = false;
        lastError_ = e;
        retry_.start();
        emit queueChanged(queue_.waiting(), e);
      });
}

}  // namespace rb::ui
