#pragma once
// A RollBench executable run as a user or a script runs it (QProcess): its exit code, its
// output, its JSON. For the tests of tests/app; ROLLBENCH_CLI is the path of rollbench-cli.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>

namespace rb::test {

struct ProcessRun {
  int exitCode = -1;  // -1 when the process crashed or did not finish in time
  QProcess::ExitStatus status = QProcess::CrashExit;
  QByteArray out, err;
  QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

// A process that outlives timeout_ms is killed and reported as crashed.
inline ProcessRun runProcess(
    const QString& program, const QStringList& args,
    const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment(),
    int timeout_ms = 120000) {
  QProcess p;
  p.setProcessEnvironment(env);
  p.start(program, args);
  const bool finished = p.waitForFinished(timeout_ms);
  if (!finished) {
    p.kill();
    p.waitForFinished(5000);
  }
  ProcessRun run;
  run.status = finished ? p.exitStatus() : QProcess::CrashExit;
  run.exitCode = run.status == QProcess::NormalExit ? p.exitCode() : -1;
  run.out = p.readAllStandardOutput();
  run.err = p.readAllStandardError();
  return run;
}

// The system's environment with the tests' own NSS database: never the user's.
inline QProcessEnvironment environmentWithNss(const QString& nssDir) {
  auto env = QProcessEnvironment::systemEnvironment();
  if (!nssDir.isEmpty()) env.insert("ROLLBENCH_NSS_DIR", nssDir);
  return env;
}

#ifdef ROLLBENCH_CLI
inline ProcessRun cli(const QStringList& args,
                      const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment(),
                      int timeout_ms = 120000) {
  return runProcess(QStringLiteral(ROLLBENCH_CLI), args, env, timeout_ms);
}
#endif

}  // namespace rb::test
