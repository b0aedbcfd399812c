// rollbench-cli archive as a lab runs it, against a real PostgreSQL 15 server the test starts:
// init, push (twice: idempotent), list --json with the contract's keys, pull with the identical
// SHA-256, approve, trend with limits; exit codes; and passwords only through libpq's PGPASSFILE —
// a password in the URL or as an option is refused, and none ever appears in an argument.
#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QUuid>
#include <QtTest>

#include "archive/archive_connection.h"
#include "cli_run.h"
#include "pg_cluster.h"
#include "sample_sessions.h"

namespace {

using Run = rb::test::ProcessRun;

QString sha256Of(const QString& path) {
  QFile f(path);
  f.open(QIODevice::ReadOnly);
  return QString::fromLatin1(
      QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex());
}

}  // namespace

class TestCliArchive : public QObject {
  Q_OBJECT

 private:
  rb::test::PgCluster pg_{{"rb_pw_user"}};
  QTemporaryDir dir_;
  QString password_ = QUuid::createUuid().toString(QUuid::WithoutBraces);
  QStringList argumentsSeen_;  // every argument given to the CLI, for the password check

  QString db(const QString& user = "rb_dba") const { return pg_.url(user, "postgres"); }
  Run cli(const QStringList& args, const QString& passfile = {}) {
    argumentsSeen_ << args;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("PGPASSFILE");
    env.insert("HOME", dir_.path());  // no ~/.pgpass of the machine's user
    if (!passfile.isEmpty()) env.insert("PGPASSFILE", passfile);
    return rb::test::cli(args, env);
  }

 private slots:
  void initTestCase() {
    const QString why = pg_.start();
    QVERIFY2(why.isEmpty(), qPrintable("the PostgreSQL test server did not start: " + why));
  }
  void cleanupTestCase() { pg_.stop(); }

  void initPushListPullTrend() {
    const Run init = cli({"archive", "init", "--db", db(), "--unsigned", "mark", "--json"});
    QVERIFY2(init.exitCode == 0, init.err.constData());
    QCOMPARE(init.json()["schema_version"].toInt(), 2);
    QCOMPARE(cli({"archive", "init", "--db", db()}).exitCode, 0);  // again: up to date

    const QString a = rb::test::writeSampleSession(dir_.filePath("a.rbsession"),
                                                   {"SN-7", "IN-360", 0.1, 0.5, 120, 50, 3, true});
    const QString b = rb::test::writeSampleSession(dir_.filePath("b.rbsession"),
                                                   {"SN-8", "IN-360", 0.2, 0.5, 120, 50, 4, true});
    const Run first = cli({"archive", "push", a, "--db", db(), "--json"});
    QVERIFY2(first.exitCode == 0, first.err.constData());
    QCOMPARE(first.json()["outcome"].toString(), QStringLiteral("stored"));
    const Run second = cli({"archive", "push", a, "--db", db(), "--json"});
    QCOMPARE(second.exitCode, 0);
    QCOMPARE(second.json()["outcome"].toString(), QStringLiteral("already_archived"));
    QCOMPARE(second.json()["id"].toInteger(), first.json()["id"].toInteger());
    QCOMPARE(cli({"archive", "push", b, "--db", db()}).exitCode, 0);

    const Run list = cli({"archive", "list", "--db", db(), "--serial", "SN-7", "--json"});
    QVERIFY2(list.exitCode == 0, list.err.constData());
    const QJsonArray sessions = list.json()["sessions"].toArray();
    QCOMPARE(sessions.size(), 1);
    const QJsonObject s = sessions.first().toObject();
    for (const char* key : {"id", "session_id", "serial", "model", "created_utc", "verdict",
                            "error_rms_deg", "content_sha256", "stand"})
      QVERIFY2(s.contains(key), key);
    QCOMPARE(s["serial"].toString(), QStringLiteral("SN-7"));
    QCOMPARE(s["content_sha256"].toString(), first.json()["content_sha256"].toString());
    QCOMPARE(s["verdict"].toString(), QStringLiteral("pass"));
    QCOMPARE(cli({"archive", "list", "--db", db(), "--model", "IN-360", "--json"})
                 .json()["sessions"]
                 .toArray()
                 .size(),
             2);
    QCOMPARE(cli({"archive", "list", "--db", db(), "--verdict", "fail", "--json"})
                 .json()["sessions"]
                 .toArray()
                 .size(),
             0);
    QCOMPARE(cli({"archive", "list", "--db", db(), "--verdict", "maybe"}).exitCode, 2);

    const QString out = dir_.filePath("pulled.rbsession");
    const QString id = QString::number(s["id"].toInteger());
    const Run pull = cli({"archive", "pull", id, "--db", db(), "--out", out});
    QVERIFY2(pull.exitCode == 0, pull.err.constData());
    QCOMPARE(sha256Of(out), sha256Of(a));
    QCOMPARE(cli({"archive", "pull", id, "--db", db(), "--out", out}).exitCode,
             1);  // never overwrites
    QCOMPARE(cli({"archive", "pull", "999999", "--db", db(), "--out", dir_.filePath("x.rbsession")})
                 .exitCode,
             1);

    for (const QJsonValue& v :
         cli({"archive", "list", "--db", db(), "--json"}).json()["sessions"].toArray()) {
      const Run ok = cli({"archive", "approve", QString::number(v.toObject()["id"].toInteger()),
                          "--db", db(), "--reason", "reviewed", "--json"});
      QVERIFY2(ok.exitCode == 0, ok.err.constData());
      QCOMPARE(ok.json()["approved_by"].toString(), QStringLiteral("rb_dba"));
    }
    const Run trend = cli({"archive", "trend", "--db", db(), "--model", "IN-360", "--json"});
    QVERIFY2(trend.exitCode == 0, trend.err.constData());
    QCOMPARE(trend.json()["points"].toArray().size(), 2);
    const QJsonObject limits = trend.json()["limits"].toObject()["error_rms_deg"].toObject();
    QCOMPARE(limits["accepted"].toInt(), 2);
    QVERIFY(limits["upper"].toDouble() > limits["mean"].toDouble());
    QCOMPARE(cli({"archive", "trend", "--db", db(), "--model", "IN-360"}).exitCode, 0);
  }

  void badInputAndUnreachableServer() {
    QCOMPARE(cli({"archive", "list"}).exitCode, 2);  // no --db
    QCOMPARE(cli({"archive", "frobnicate", "--db", db()}).exitCode, 2);
    QCOMPARE(cli({"archive", "push", dir_.filePath("missing.rbsession"), "--db", db()}).exitCode,
             2);
    const Run down =
        cli({"archive", "list", "--db", "host=" + dir_.filePath("no-server") + " dbname=x"});
    QCOMPARE(down.exitCode, 1);
    QVERIFY2(down.err.contains("cannot connect"), down.err.constData());
  }

  void passwordsOnlyThroughLibpq() {
    // In the URL (both forms) or as an option: refused, and the password is not echoed.
    const QString secret = "not-" + password_;
    for (const QString& url : {"postgresql://rb_pw_user:" + secret + "@localhost/postgres",
                               "host=/tmp dbname=postgres password=" + secret}) {
      QProcess p;
      p.start(ROLLBENCH_CLI, {"archive", "list", "--db", url});
      p.waitForFinished(60000);
      QCOMPARE(p.exitCode(), 2);
      const QByteArray err = p.readAllStandardError();
      QVERIFY2(err.contains("pgpass"), err.constData());
      QVERIFY(!err.contains(secret.toUtf8()));
    }
    QCOMPARE(cli({"archive", "list", "--db", db(), "--password", "x"}).exitCode, 2);
    QVERIFY(!cli({"archive", "--help"}).out.contains("--password"));

    // A role that must give a password gets it from PGPASSFILE, the way libpq reads it.
    {
      rb::archive::ArchiveConnection su(db());
      su.script("role", "CREATE ROLE rb_pw_user LOGIN IN ROLE rollbench_qa");
      QSqlQuery q(su.db());
      QVERIFY(q.exec("SET password_encryption = 'scram-sha-256'"));
      QVERIFY(q.exec("ALTER ROLE rb_pw_user PASSWORD '" + password_ + "'"));
    }
    const QString passfile = dir_.filePath("pgpass");
    QFile f(passfile);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QStringLiteral("*:*:*:rb_pw_user:%1\n").arg(password_).toUtf8());
    f.close();
    f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    const Run without = cli({"archive", "list", "--db", db("rb_pw_user")});
    QCOMPARE(without.exitCode, 1);
    QVERIFY2(without.err.contains("password"), without.err.constData());
    const Run with = cli({"archive", "list", "--db", db("rb_pw_user"), "--json"}, passfile);
    QVERIFY2(with.exitCode == 0, with.err.constData());
    QVERIFY(with.json()["sessions"].toArray().size() >= 2);
    // No command line of this test ever held the password.
    for (const QString& arg : argumentsSeen_) QVERIFY2(!arg.contains(password_), qPrintable(arg));
  }
};

QTEST_GUILESS_MAIN(TestCliArchive)
#include "tst_cli_archive.moc"
