#pragma once
// For tests that prove no secret reaches a child process: wrappers for `tools` first on PATH,
// each appending its argv and environment to `logPath`, then running the real /usr/bin tool.
#include <QDir>
#include <QFile>
#include <QStringList>

namespace rb::test {

// Returns false when a wrapper cannot be written.
inline bool installToolLog(const QString& binDir, const QString& logPath,
                           const QStringList& tools) {
  if (!QDir().mkpath(binDir)) return false;
  for (const QString& tool : tools) {
    QFile script(binDir + "/" + tool);
    if (!script.open(QIODevice::WriteOnly)) return false;
    script.write(
        QStringLiteral(
            "#!/bin/sh\n{ echo \"argv: $0 $*\"; env; echo; } >> '%1'\nexec /usr/bin/%2 \"$@\"\n")
            .arg(logPath, tool)
            .toUtf8());
    script.close();
    script.setPermissions(script.permissions() | QFileDevice::ExeOwner);
  }
  qputenv("PATH", (binDir + ":" + qEnvironmentVariable("PATH")).toLocal8Bit());
  return true;
}

}  // namespace rb::test
