#pragma once
// Private to core/report: running the NSS and OpenSSL command-line tools. A password reaches a
// tool only as a file it reads (SecretFile), never in its arguments or its environment.
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <memory>

#include "report/signing.h"

namespace rb::report {

// Runs `program` with `args` (stdin closed, so that a tool that would prompt fails instead);
// returns stdout and stderr; throws rb::Error naming the tool unless it exits with 0.
QString runTool(const QString& program, const QStringList& args);

// A password as a file (mode 0600, in a private 0700 directory), removed when destroyed.
class SecretFile {
 public:
  explicit SecretFile(const Password& password);
  const QString& path() const { return path_; }

 private:
  QTemporaryDir dir_;
  QString path_;
};

// {option, FILE} with `password` in FILE (kept alive by `file`); {} without a password.
QStringList passwordFileArgs(const Password& password, const QString& option,
                             std::unique_ptr<SecretFile>& file);

}  // namespace rb::report
