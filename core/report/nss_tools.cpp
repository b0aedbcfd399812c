#include "report/nss_tools.h"

#include <unistd.h>
#include <QFile>
#include <QProcess>

#include "dsp/error.h"

namespace rb::report {

QString runTool(const QString& program, const QStringList& args) {
  QProcess p;
  // A session of its own, without a controlling terminal: a tool that would ask for a password
  // on /dev/tty fails at once instead of waiting for an answer nobody gives.
  p.setChildProcessModifier([] { setsid(); });
  p.start(program, args);
  if (!p.waitForStarted(10000))
    throw rb::Error("cannot run " + program.toStdString() + " (is it installed?)");
  p.closeWriteChannel();
  p.waitForFinished(60000);
  const QString out = QString::fromLocal8Bit(p.readAllStandardOutput() + p.readAllStandardError());
  if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
    throw rb::Error(program.toStdString() + " " + args.join(' ').toStdString() +
                    " failed: " + out.trimmed().toStdString());
  return out;
}

SecretFile::SecretFile(const Password& password) {
  QFile file(dir_.filePath(QStringLiteral("secret")));
  if (!dir_.isValid() || !file.open(QIODevice::WriteOnly) ||
      !file.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner) ||
      file.write(password.utf8()) != password.utf8().size() || !file.flush())
    throw rb::Error("cannot hand a password to the NSS tools (" + file.errorString().toStdString() +
                    ")");
  path_ = file.fileName();
}

QStringList passwordFileArgs(const Password& password, const QString& option,
                             std::unique_ptr<SecretFile>& file) {
  if (password.isEmpty()) return {};
  file = std::make_unique<SecretFile>(password);
  return {option, file->path()};
}

}  // namespace rb::report
