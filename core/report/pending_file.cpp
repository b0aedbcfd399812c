#include "report/pending_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryFile>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "dsp/error.h"

namespace rb::report {

PendingFile::PendingFile(const QString& target) : target_(target) {
  const QFileInfo info(target);
  // Hidden and named after the target, so that a file left by a power cut explains itself.
  QTemporaryFile reserve(
      info.dir().filePath(QStringLiteral(".%1.XXXXXX.part").arg(info.fileName())));
  reserve.setAutoRemove(false);
  if (!reserve.open())
    throw rb::Error(target.toStdString() + ": cannot write in its folder (" +
                    reserve.errorString().toStdString() + ")");
  path_ = reserve.fileName();
}

PendingFile::~PendingFile() {
  if (!committed_) QFile::remove(path_);
}

void PendingFile::commit() {
  if (committed_) return;
  // rename(2) replaces the target atomically; QFile::rename refuses an existing target.
  if (std::rename(QFile::encodeName(path_).constData(), QFile::encodeName(target_).constData()) !=
      0)
    throw rb::Error(target_.toStdString() + ": cannot move the finished file into place (" +
                    std::strerror(errno) + ")");
  committed_ = true;
}

}  // namespace rb::report
