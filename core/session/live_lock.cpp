#include "session/live_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <QCoreApplication>
#include <QFile>
#include <cerrno>
#include <cstring>

#include "session/session_types.h"

namespace rb::session {
namespace {

QString systemError(int error) {
  return QString::fromLocal8Bit(std::strerror(error));
}

int openFile(const QString& path, int flags) {
  const QByteArray native = QFile::encodeName(path);
  int fd = -1;
  do fd = ::open(native.constData(), flags | O_CLOEXEC, 0644);
  while (fd < 0 && errno == EINTR);
  return fd;
}

bool tryLock(int fd, int operation) {
  int rc = -1;
  do rc = ::flock(fd, operation | LOCK_NB);
  while (rc < 0 && errno == EINTR);
  return rc == 0;
}

}  // namespace

QString LiveLock::liveMessage(const QString& path, Operation operation) {
  switch (operation) {
    case Operation::Reanalyse:
      return QCoreApplication::translate(
                 "rb::session::LiveLock",
                 "%1: recording in progress (a writer holds the session open); re-analyse it "
                 "after the recording has closed")
          .arg(path);
    case Operation::IssueProtocol:
      return QCoreApplication::translate(
                 "rb::session::LiveLock",
                 "%1: recording in progress (a writer holds the session open); issue a protocol "
                 "of it after the recording has closed")
          .arg(path);
    case Operation::Change:
      break;
  }
  return QCoreApplication::translate("rb::session::LiveLock",
                                     "%1: recording in progress (a writer holds the session open);"
                                     " change it after the recording has closed")
      .arg(path);
}

LiveLock LiveLock::claimNew(const QString& path) {
  const int fd = openFile(path, O_RDWR | O_CREAT | O_EXCL);
  if (fd < 0) {
    const int error = errno;
    if (error == EEXIST)
      throw SessionError(path.toStdString() + ": exists already; a session is never overwritten");
    throw SessionError(path.toStdString() + ": cannot create (" + systemError(error).toStdString() +
                       ")");
  }
  // Nobody else can hold a lock on a file this call has just created.
  tryLock(fd, LOCK_EX);
  return LiveLock(path, fd);
}

LiveLock LiveLock::acquire(const QString& path) {
  const int fd = openFile(path, O_RDONLY);
  if (fd < 0)
    throw SessionError(path.toStdString() + ": cannot open (" + systemError(errno).toStdString() +
                       ")");
  if (!tryLock(fd, LOCK_EX)) {
    const int error = errno;
    ::close(fd);
    if (error == EWOULDBLOCK)
      throw SessionError(liveMessage(path, Operation::Change).toStdString());
    throw SessionError(path.toStdString() + ": cannot lock (" + systemError(error).toStdString() +
                       ")");
  }
  return LiveLock(path, fd);
}

bool LiveLock::isHeld(const QString& path) {
  const int fd = openFile(path, O_RDONLY);
  if (fd < 0) return false;
  // A shared lock conflicts only with a writer's exclusive one: readers never see each other.
  const bool free = tryLock(fd, LOCK_SH);
  const bool held = !free && errno == EWOULDBLOCK;
  ::close(fd);  // also drops the shared lock
  return held;
}

LiveLock::~LiveLock() {
  release();
}

LiveLock::LiveLock(LiveLock&& other) noexcept : path_(std::move(other.path_)), fd_(other.fd_) {
  other.fd_ = -1;
}

LiveLock& LiveLock::operator=(LiveLock&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

void LiveLock::release() {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
}

void LiveLock::releaseAndRemoveIfEmpty() {
  if (fd_ < 0) return;
  struct stat st {};
  // Removed while still locked, so no other process can have started writing it in between.
  if (::fstat(fd_, &st) == 0 && st.st_size == 0) QFile::remove(path_);
  release();
}

}  // namespace rb::session
