#pragma once
// The stand's local queue of pushes for when the archive cannot be reached. A session is first
// copied into the queue folder (written to a temporary file and renamed, so a crash leaves either
// nothing or a whole copy), then pushed; it leaves the queue only once the archive holds it.
// Nothing blocks the test and nothing is lost: a server that is down leaves every entry waiting
// for the next drain; a session the lab's policy refuses stays, marked refused, for a person to
// look at. Files: <sha256>.rbsession and <sha256>.json (source, queued time, attempts, error).
// Not thread-safe: one drain at a time per folder (the GUI drains on one worker).
#include <QString>
#include <vector>

#include "archive/archive_store.h"

namespace rb::archive {

class OfflineQueue {
 public:
  struct Entry {
    QString file;    // the queued copy
    QString source;  // where it was queued from
    QString sha256;  // of the file
    QString queuedUtc, lastAttemptUtc, lastError;
    int attempts = 0;
    bool refused = false;  // the archive's policy refused it: not retried
  };
  struct DrainReport {
    bool reachable = true;
    QString error;                    // why the server could not be reached
    std::vector<PushResult> results;  // of the entries pushed this time
    int stored = 0, alreadyArchived = 0, refused = 0, waiting = 0;
  };

  explicit OfflineQueue(QString folder);
  // ~/.local/share/<organisation>/<application>/archive-queue (QStandardPaths).
  static QString defaultFolder();
  const QString& folder() const { return folder_; }

  // Copies the session into the queue (once per file SHA-256); throws ArchiveError on I/O errors.
  Entry enqueue(const QString& sessionPath);
  std::vector<Entry> entries() const;  // oldest first
  int waiting() const;                 // entries not refused

  // Connects to url and pushes every waiting entry, oldest first; stops at the first sign that
  // the server is unreachable. Never throws for a bad entry: one that is no readable session is
  // marked refused with the reason.
  DrainReport drain(const QString& url);

 private:
  void save(const Entry& e) const;
  QString folder_;
};

}  // namespace rb::archive
