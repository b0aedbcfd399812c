#pragma once
// The lab's archive as a source of the session browser, and the stand's pushes to it. Every call
// to the server runs off the GUI thread (its own QtSql connection on the worker) and answers by
// signal, so nothing blocks a test. Pushes go through the offline queue: the session is copied
// into the queue first, then the queue is drained; while the server is unreachable the entries
// wait (queueChanged shows how many and why) and a timer retries, so nothing is lost.
#include <QObject>
#include <QTimer>
#include <vector>

#include "archive/archive_store.h"
#include "archive/offline_queue.h"

namespace rb::ui {

class ArchiveSource : public QObject {
  Q_OBJECT
 public:
  // queueFolder empty: OfflineQueue::defaultFolder().
  explicit ArchiveSource(QString queueFolder = {}, QObject* parent = nullptr);

  QString url() const { return url_; }
  void setUrl(const QString& url) { url_ = url; }
  int waiting() const { return queue_.waiting(); }
  const archive::OfflineQueue& queue() const { return queue_; }
  void setRetryInterval(int ms) { retry_.setInterval(ms); }

  void list(const archive::ListFilter& filter);
  // Pulls into a temporary file that is read-only for the session view; pulled(id, path).
  void pull(qint64 id);
  void trend(const QString& model);
  // Queues the session and drains the queue.
  void push(const QString& sessionPath);
  void drain();
  // A test has finished and saved its session: pushed when the settings say so.
  void sessionFinished(const QString& sessionPath, bool pushOnClose);

 signals:
  void listed(const std::vector<rb::archive::ArchivedSession>& rows);
  void pulled(qint64 id, const QString& path);
  void trended(const rb::archive::Trend& trend);
  void pushed(const rb::archive::PushResult& result);
  void queueChanged(int waiting, const QString& lastError);
  void failed(const QString& what, const QString& message);

 private:
  QString tempFolder();
  QString url_;
  archive::OfflineQueue queue_;
  QTimer retry_;
  bool draining_ = false, drainAgain_ = false;
  QString lastError_, tempFolder_;
};

}  // namespace rb::ui
