#pragma once
// A throwaway PostgreSQL cluster for the archive tests: initdb in a temporary folder, the server
// on a Unix socket only (listen_addresses = ''), stopped when the object goes away. As root (CI),
// initdb refuses to run, so the cluster belongs to the "postgres" system user Debian's package
// creates and every server command runs through runuser. A watchdog shell stops the server if
// the test process dies without running the destructor (a crash, an abort).
//
// Authentication: trust on the socket for every role except those named in scramRoles, which
// must give a password (from PGPASSFILE, as a lab would) — that is how the tests prove the
// password path without ever putting a password on a command line.
//
// start() returns an empty string or the reason it failed; the tests FAIL on a reason (a skipped
// archive test would hide a missing server).
#include <grp.h>
#include <pwd.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>

#include <memory>

namespace rb::test {

class PgCluster {
 public:
  explicit PgCluster(QStringList scramRoles = {}) : scramRoles_(std::move(scramRoles)) {}
  ~PgCluster() { stop(); }
  PgCluster(const PgCluster&) = delete;
  PgCluster& operator=(const PgCluster&) = delete;

  static QString binDir() { return QStringLiteral("/usr/lib/postgresql/15/bin"); }
  QString socketDir() const { return dir_ ? dir_->path() + "/socket" : QString(); }
  QString superuser() const { return QStringLiteral("rb_dba"); }
  // A libpq URL as `archive --db` takes it.
  QString url(const QString& user, const QString& db = QStringLiteral("postgres")) const {
    return QStringLiteral("host=%1 dbname=%2 user=%3").arg(socketDir(), db, user);
  }
  QString logText() const {
    QFile f(dir_ ? dir_->path() + "/server.log" : QString());
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()).right(2000) : QString();
  }
  bool running() const { return running_; }

  QString start() {
    if (!QFile::exists(binDir() + "/initdb"))
      return "PostgreSQL 15 is not installed (" + binDir() +
             "/initdb missing): run scripts/setup.sh";
    dir_ = std::make_unique<QTemporaryDir>(QDir::tempPath() + "/rollbench-pg-XXXXXX");
    if (!dir_->isValid()) return QStringLiteral("cannot create a temporary folder");
    if (QString why = prepareFolders(); !why.isEmpty()) return why;
    QString out;
    if (!runAsOwner({binDir() + "/initdb", "-D", dataDir(), "-U", superuser(), "-A", "trust", "-E",
                     "UTF8", "--locale=C", "--no-sync"},
                    &out))
      return "initdb failed: " + out;
    if (QString why = writeHba(); !why.isEmpty()) return why;
    return serverStart();
  }

  // Starts the server again after stopServer() (the offline-queue test).
  QString serverStart() {
    QString out;
    const QString options = QStringLiteral(
                                "-k %1 -c listen_addresses='' -c fsync=off "
                                "-c full_page_writes=off -c synchronous_commit=off")
                                .arg(socketDir());
    if (!runAsOwner({binDir() + "/pg_ctl", "-D", dataDir(), "-l", dir_->path() + "/server.log",
                     "-o", options, "-w", "-t", "60", "start"},
                    &out))
      return "pg_ctl start failed: " + out + "\n" + logText();
    running_ = true;
    startWatchdog();
    return {};
  }

  void stopServer() {
    if (!running_) return;
    QString out;
    runAsOwner({binDir() + "/pg_ctl", "-D", dataDir(), "-m", "fast", "-w", "stop"}, &out);
    running_ = false;
  }

  void stop() {
    stopServer();
    if (watchdog_ > 0) ::kill(watchdog_, SIGTERM);
    watchdog_ = 0;
    dir_.reset();
  }

 private:
  QString dataDir() const { return dir_->path() + "/data"; }
  static bool isRoot() { return ::geteuid() == 0; }

  QString prepareFolders() {
    for (const QString& sub : {QStringLiteral("data"), QStringLiteral("socket")})
      if (!QDir(dir_->path()).mkdir(sub)) return "cannot create " + dir_->path() + "/" + sub;
    if (!isRoot()) return {};
    const passwd* pw = ::getpwnam("postgres");
    if (!pw)
      return QStringLiteral(
          "running as root, but there is no 'postgres' user (install postgresql)");
    // The postgres user must reach the folder and own the data and socket folders.
    ::chmod(dir_->path().toLocal8Bit().constData(), 0755);
    for (const QString& p : {dir_->path(), dataDir(), socketDir()})
      if (::chown(p.toLocal8Bit().constData(), pw->pw_uid, pw->pw_gid) != 0)
        return "cannot give " + p + " to the postgres user";
    ::chmod(dataDir().toLocal8Bit().constData(), 0700);
    ::chmod(socketDir().toLocal8Bit().constData(), 0777);  // the tests connect as root
    return {};
  }

  QString writeHba() {
    QString hba;
    for (const QString& role : scramRoles_) hba += "local all " + role + " scram-sha-256\n";
    hba += "local all all trust\n";
    QFile f(dataDir() + "/pg_hba.conf");
    // As root the file belongs to postgres; root may still write it.
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(hba.toUtf8()) < 0)
      return "cannot write pg_hba.conf: " + f.errorString();
    return {};
  }

  bool runAsOwner(QStringList command, QString* output) const {
    if (isRoot()) command = QStringList{"runuser", "-u", "postgres", "--"} + command;
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.setWorkingDirectory(QDir::tempPath());
    p.start(command.takeFirst(), command);
    const bool ok =
        p.waitForFinished(120000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
    *output = QString::fromLocal8Bit(p.readAll()) + p.errorString();
    return ok;
  }

  // Stops the server (immediate) once this test process is gone, however it ended.
  void startWatchdog() {
    if (watchdog_ > 0) ::kill(watchdog_, SIGTERM);
    QString script = QStringLiteral(
                         "while kill -0 %1 2>/dev/null; do sleep 1; done; %2 %3/pg_ctl -D %4 "
                         "-m immediate stop >/dev/null 2>&1")
                         .arg(::getpid())
                         .arg(isRoot() ? QStringLiteral("runuser -u postgres --") : QString(),
                              binDir(), dataDir());
    qint64 pid = 0;
    if (QProcess::startDetached("sh", {"-c", script}, QDir::tempPath(), &pid))
      watchdog_ = static_cast<pid_t>(pid);
  }

  QStringList scramRoles_;
  std::unique_ptr<QTemporaryDir> dir_;
  bool running_ = false;
  pid_t watchdog_ = 0;
};

}  // namespace rb::test
