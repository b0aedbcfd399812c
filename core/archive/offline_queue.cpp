#include "archive/offline_queue.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QStandardPaths>
#include <algorithm>

namespace rb::archive {
namespace {

QString utcNow() {
  return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
}

QString fileSha256(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    throw ArchiveError(path.toStdString() + ": cannot read: " + f.errorString().toStdString());
  QCryptographicHash hash(QCryptographicHash::Sha256);
  hash.addData(&f);
  return QString::fromLatin1(hash.result().toHex());
}

QJsonObject toJson(const OfflineQueue::Entry& e) {
  return {{"source", e.source},        {"sha256", e.sha256},
          {"queued_utc", e.queuedUtc}, {"last_attempt_utc", e.lastAttemptUtc},
          {"last_error", e.lastError}, {"attempts", e.attempts},
          {"refused", e.refused}};
}

OfflineQueue::Entry fromJson(const QString& file, const QJsonObject& o) {
  OfflineQueue::Entry e;
  e.file = file;
  e.source = o["source"].toString(), e.sha256 = o["sha256"].toString();
  e.queuedUtc = o["queued_utc"].toString(), e.lastAttemptUtc = o["last_attempt_utc"].toString();
  e.lastError = o["last_error"].toString();
  e.attempts = o["attempts"].toInt(), e.refused = o["refused"].toBool();
  return e;
}

void copyAtomically(const QString& from, const QString& to) {
  QFile in(from);
  QSaveFile out(to);
  if (!in.open(QIODevice::ReadOnly) || !out.open(QIODevice::WriteOnly))
    throw ArchiveError("archive queue: cannot copy " + from.toStdString() + " to " +
                       to.toStdString());
  QByteArray block;
  while (!(block = in.read(1 << 20)).isEmpty())
    if (out.write(block) != block.size())
      throw ArchiveError("archive queue: cannot write " + to.toStdString() + ": " +
                         out.errorString().toStdString());
  if (!out.commit())
    throw ArchiveError("archive queue: cannot write " + to.toStdString() + ": " +
                       out.errorString().toStdString());
}

}  // namespace

OfflineQueue::OfflineQueue(QString folder) : folder_(std::move(folder)) {}

QString OfflineQueue::defaultFolder() {
  return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/archive-queue";
}

void OfflineQueue::save(const Entry& e) const {
  QSaveFile f(QDir(folder_).filePath(e.sha256 + ".json"));
  if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(toJson(e)).toJson()) < 0 ||
      !f.commit())
    throw ArchiveError("archive queue: cannot write " + f.fileName().toStdString() + ": " +
                       f.errorString().toStdString());
}

OfflineQueue::Entry OfflineQueue::enqueue(const QString& sessionPath) {
  if (!QDir().mkpath(folder_))
    throw ArchiveError("archive queue: cannot create the folder " + folder_.toStdString());
  Entry e;
  e.sha256 = fileSha256(sessionPath);
  e.file = QDir(folder_).filePath(e.sha256 + ".rbsession");
  for (const Entry& queued : entries())
    if (queued.sha256 == e.sha256) return queued;
  e.source = QFileInfo(sessionPath).absoluteFilePath();
  e.queuedUtc = utcNow();
  copyAtomically(sessionPath, e.file);
  if (fileSha256(e.file) != e.sha256)
    throw ArchiveError("archive queue: the copy of " + sessionPath.toStdString() +
                       " differs from the original (the file changed while it was copied)");
  save(e);
  return e;
}

std::vector<OfflineQueue::Entry> OfflineQueue::entries() const {
  std::vector<Entry> out;
  const QDir dir(folder_);
  for (const QString& name : dir.entryList({"*.json"}, QDir::Files)) {
    QFile f(dir.filePath(name));
    if (!f.open(QIODevice::ReadOnly)) continue;
    Entry e = fromJson(dir.filePath(QFileInfo(name).completeBaseName() + ".rbsession"),
                       QJsonDocument::fromJson(f.readAll()).object());
    if (QFileInfo::exists(e.file)) out.push_back(std::move(e));
  }
  std::sort(out.begin(), out.end(),
            [](const Entry& a, const Entry& b) { return a.queuedUtc < b.queuedUtc; });
  return out;
}

int OfflineQueue::waiting() const {
  const auto all = entries();
  return static_cast<int>(
      std::count_if(all.begin(), all.end(), [](const Entry& e) { return !e.refused; }));
}

OfflineQueue::DrainReport OfflineQueue::drain(const QString& url) {
  DrainReport report;
  std::vector<Entry> pending;
  for (Entry& e : entries())
    if (!e.refused) pending.push_back(e);
  report.waiting = static_cast<int>(pending.size());
  if (pending.empty()) return report;
  std::unique_ptr<ArchiveConnection> c;
  try {
    c = std::make_unique<ArchiveConnection>(url);
  } catch (const ArchiveError& e) {
    report.reachable = false;
    report.error = QString::fromUtf8(e.what());
    return report;
  }
  for (Entry& e : pending) {
    ++e.attempts;
    e.lastAttemptUtc = utcNow();
    try {
      PushResult r = pushSession(*c, e.file);
      if (r.outcome == PushResult::Outcome::Refused) {
        e.refused = true, e.lastError = r.reason;
        save(e);
        ++report.refused;
      } else {
        ++(r.outcome == PushResult::Outcome::Stored ? report.stored : report.alreadyArchived);
        QFile::remove(QDir(folder_).filePath(e.sha256 + ".json"));
        QFile::remove(e.file);
      }
      --report.waiting;
      report.results.push_back(std::move(r));
    } catch (const ArchiveError& x) {
      e.lastError = QString::fromUtf8(x.what());
      save(e);
      if (x.unreachable()) {
        report.reachable = false, report.error = e.lastError;
        break;
      }
    } catch (const std::exception& x) {  // not a readable session: a person must look at it
      e.refused = true, e.lastError = QString::fromUtf8(x.what());
      save(e);
      ++report.refused, --report.waiting;
    }
  }
  return report;
}

}  // namespace rb::archive
