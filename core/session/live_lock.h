#pragma once
// The mark of a live session: every SessionWriter (recording or appending a review) holds an
// exclusive flock(2) on the session file for its whole life. The kernel drops the lock when the
// process ends in any way (kill -9, crash), so a session whose writer died is never "live".
// flock locks belong to the open file, not to the process, so a second writer in the same
// process is refused too, and they are independent of SQLite's own fcntl locks on the file.
// Readers only test the lock (isHeld) and never wait for it or block a writer.
#include <QString>

namespace rb::session {

class LiveLock {
 public:
  // Creates `path` exclusively (O_CREAT | O_EXCL) and locks it: of two processes creating the
  // same session at once, exactly one succeeds. Throws SessionError naming the path otherwise.
  static LiveLock claimNew(const QString& path);
  // Locks an existing session; throws SessionError when a writer holds it (live) or it cannot
  // be opened.
  static LiveLock acquire(const QString& path);
  // True while a writer, in any process, holds the session open.
  static bool isHeld(const QString& path);
  // What a live session refuses, each with its own whole sentence (translatable).
  enum class Operation { Change, Reanalyse, IssueProtocol };
  // The message for an operation refused on a live session.
  static QString liveMessage(const QString& path, Operation operation);

  LiveLock() = default;
  ~LiveLock();
  LiveLock(LiveLock&& other) noexcept;
  LiveLock& operator=(LiveLock&& other) noexcept;
  LiveLock(const LiveLock&) = delete;
  LiveLock& operator=(const LiveLock&) = delete;

  bool held() const { return fd_ >= 0; }
  const QString& path() const { return path_; }
  void release();
  // A file claimNew() made that nothing has written yet is removed (an unused claim leaves no
  // empty file behind); otherwise the same as release().
  void releaseAndRemoveIfEmpty();

 private:
  LiveLock(QString path, int fd) : path_(std::move(path)), fd_(fd) {}
  QString path_;
  int fd_ = -1;
};

}  // namespace rb::session
