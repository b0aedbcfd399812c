// rollbench-cli on sessions that are live, damaged or wanted twice, run as a user runs it: a
// recording held open by another process is reported as "recording in progress" and refused for
// re-analysis and protocols (exit 2, nothing changed); two `record` runs onto one path leave one
// session and one clean refusal; `session info` reports damage as `session verify` does (exit
// 1); a protocol that cannot be completed leaves no file behind.
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_run.h"

namespace {

using Run = rb::test::ProcessRun;

Run cli(const QStringList& args, const QString& nssDir = {}) {
  return rb::test::cli(args, rb::test::environmentWithNss(nssDir));
}

QJsonObject json(const Run& r) {
  return QJsonDocument::fromJson(r.out).object();
}

QByteArray fileBytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A closed, analysed session from the real NBP1406 Seapath 200 / 330 pair.
QString importSession(const QTemporaryDir& dir, const QString& name) {
  const QString base = QStringLiteral(ROLLBENCH_TEST_DATA "/field/openrvdas_NBP1406_seapath");
  const QString path = dir.filePath(name);
  const Run r =
      cli({"session", "import", "--reference", base + "200/psxn23_roll_pitch_heading_heave.csv",
           "--device", base + "330/psxn23_roll_pitch_heading_heave.csv", "--column", "roll_deg",
           "--time-column", "utc_iso", "--out", path});
  return r.exitCode == 0 ? path : QString();
}

// The file change counter (header offset 24): SQLite reads the file as before, but the
// whole-file seal no longer matches -- a session changed after it was closed.
void breakSeal(const QString& path) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::ReadWrite));
  QVERIFY(f.seek(27));
  char c = 0;
  QVERIFY(f.getChar(&c));
  QVERIFY(f.seek(27));
  QVERIFY(f.putChar(static_cast<char>(c ^ 0x5A)));
}

QStringList filesIn(const QString& dir) {
  return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

const char* kProgram =
    R"({"format": "rollbench-program", "version": 1, "duration_s": 8, "ramp_s": 1,
  "harmonics": [{"frequency_hz": 0.25, "amplitude_deg": 3, "phase_rad": 0}],
  "limits": {"max_angle_deg": 30, "max_rate_dps": 30, "max_acc_dps2": 60,
             "min_frequency_hz": 0.01, "max_frequency_hz": 2}})";

}  // namespace

class TestCliSession : public QObject {
  Q_OBJECT
 private slots:
  void liveSessionIsReportedAndRefused() {
    QTemporaryDir dir;
    const QString path = dir.filePath("live.rbsession");
    QProcess writer;  // another process records in real time and closes cleanly after 15 s
    writer.start(SESSION_WRITER, {path, "15"});
    QVERIFY(writer.waitForStarted());
    QByteArray output;
    while (!output.contains("appended 1.000") && writer.waitForReadyRead(10000))
      output += writer.readAllStandardOutput();
    QVERIFY2(output.contains("appended 1.000"), "the writer did not start recording");

    const Run info = cli({"session", "info", path});
    QVERIFY2(info.exitCode == 0, info.out + info.err);
    QVERIFY2(info.out.contains("recording in progress"), info.out.constData());
    QVERIFY2(!info.out.contains("interrupted") && !info.out.contains("NOT closed"),
             info.out.constData());
    const Run infoJson = cli({"session", "info", path, "--json"});
    QVERIFY(json(infoJson)["live"].toBool());
    QCOMPARE(json(infoJson)["runs"].toArray()[0].toObject()["status"].toString(),
             QString("running"));

    const Run verify = cli({"session", "verify", path});
    QVERIFY2(verify.exitCode == 0, verify.out + verify.err);
    QVERIFY2(verify.out.contains("recording in progress"), verify.out.constData());
    QVERIFY2(!verify.out.contains("crash") && !verify.out.contains("interrupted"),
             verify.out.constData());

    const Run reanalyze = cli({"session", "reanalyze", path});
    QCOMPARE(reanalyze.status, QProcess::NormalExit);
    QCOMPARE(reanalyze.exitCode, 2);
    QVERIFY2(reanalyze.err.contains("recording in progress"), reanalyze.err.constData());

    const QString pdf = dir.filePath("live.pdf");
    const Run protocol = cli({"protocol", path, "--out", pdf, "--no-record"}, dir.filePath("nss"));
    QCOMPARE(protocol.status, QProcess::NormalExit);
    QCOMPARE(protocol.exitCode, 2);
    QVERIFY2(protocol.err.contains("recording in progress"), protocol.err.constData());
    QVERIFY(!QFile::exists(pdf));

    // The recording was not disturbed: it completes and closes cleanly.
    QVERIFY(writer.waitForFinished(60000));
    output += writer.readAllStandardOutput();
    QCOMPARE(writer.exitCode(), 0);
    QVERIFY2(output.contains("closed\n"), output.right(200).constData());
    const Run after = cli({"session", "info", path, "--json"});
    QCOMPARE(after.exitCode, 0);
    const QJsonObject o = json(after);
    QVERIFY(o["closed_cleanly"].toBool());
    QVERIFY(!o["live"].toBool());
    QCOMPARE(o["runs"].toArray()[0].toObject()["status"].toString(), QString("completed"));
    QCOMPARE(o["streams"].toArray()[0].toObject()["samples"].toInteger(), 15000);
    QCOMPARE(cli({"session", "verify", path}).exitCode, 0);
  }

  void twoRecordsOntoOnePath() {
    QTemporaryDir dir;
    QFile program(dir.filePath("program.json"));
    QVERIFY(program.open(QIODevice::WriteOnly));
    program.write(kProgram);
    program.close();
    const QString path = dir.filePath("twice.rbsession");
    const QStringList args{"record",   "--stand",   "sim",
                           "--sensor", "sim",       "--sensor-format",
                           "psxn23",   "--program", program.fileName(),
                           "--out",    path,        "--speed",
                           "8"};
    QProcess a, b;
    a.start(ROLLBENCH_CLI, args);
    b.start(ROLLBENCH_CLI, args);
    QVERIFY(a.waitForFinished(120000) && b.waitForFinished(120000));
    QCOMPARE(a.exitStatus(), QProcess::NormalExit);  // never SIGABRT
    QCOMPARE(b.exitStatus(), QProcess::NormalExit);
    const QList<int> codes{a.exitCode(), b.exitCode()};
    const QByteArray errors[] = {a.readAllStandardError(), b.readAllStandardError()};
    QVERIFY2(codes.contains(0) && codes.contains(2),
             qPrintable(QStringLiteral("exit codes %1 and %2: %3 %4")
                            .arg(codes[0])
                            .arg(codes[1])
                            .arg(QString::fromUtf8(errors[0]), QString::fromUtf8(errors[1]))));
    const QByteArray& loserErr = errors[codes[0] == 2 ? 0 : 1];
    QVERIFY2(loserErr.contains("exists"), loserErr.constData());
    QVERIFY2(!loserErr.contains("terminate"), loserErr.constData());
    const Run verify = cli({"session", "verify", path});
    QVERIFY2(verify.exitCode == 0, verify.out.constData());
    const Run info = cli({"session", "info", path, "--json"});
    QCOMPARE(json(info)["runs"].toArray()[0].toObject()["status"].toString(), QString("completed"));
  }

  void infoReportsDamageAsVerifyDoes() {
    QTemporaryDir dir;
    const QString intact = importSession(dir, "intact.rbsession");
    QVERIFY(!intact.isEmpty());
    QCOMPARE(cli({"session", "info", intact}).exitCode, 0);
    // The one verdict, with its rule and U (no tolerance recorded: no statement).
    const QJsonObject verdict =
        json(cli({"session", "info", intact, "--json"}))["verdict"].toObject();
    QCOMPARE(verdict["decision"].toString(), QString("no statement"));
    QCOMPARE(verdict["decision_rule"].toString(), QString("guarded"));
    QVERIFY2(verdict["expanded_deg"].toDouble() > 0.0, qPrintable(QJsonDocument(verdict).toJson()));

    const QString tampered = dir.filePath("tampered.rbsession");
    QVERIFY(QFile::copy(intact, tampered));
    breakSeal(tampered);
    const Run info = cli({"session", "info", tampered});
    QCOMPARE(info.status, QProcess::NormalExit);
    QCOMPARE(info.exitCode, 1);
    QVERIFY2(info.out.contains("ERROR") && info.out.contains("seal"), info.out.constData());
    QVERIFY2(info.out.contains("DAMAGED"), info.out.constData());
    const Run verify = cli({"session", "verify", tampered});
    QCOMPARE(verify.exitCode, 1);
    for (const QByteArray& line : verify.out.split('\n'))
      if (line.startsWith("ERROR"))
        QVERIFY2(info.out.contains(line), line.constData());  // the same issues

    // Truncated: the counts are those of the chunks that can still be read, as verify finds them.
    // A 3 s recording at 1 kHz has ~60 chunks per stream, laid out last in the file.
    const QString truncated = dir.filePath("truncated.rbsession");
    QProcess writer;
    writer.start(SESSION_WRITER, {truncated, "3"});
    QVERIFY(writer.waitForFinished(60000) && writer.exitCode() == 0);
    QVERIFY(QFile::resize(truncated, QFileInfo(truncated).size() * 8 / 10));
    const Run cut = cli({"session", "info", truncated, "--json"});
    QCOMPARE(cut.status, QProcess::NormalExit);
    QCOMPARE(cut.exitCode, 1);
    const QJsonObject o = json(cut);
    QVERIFY(o["damaged"].toBool());
    qint64 readable = 0;
    for (const auto& s : o["streams"].toArray()) readable += s.toObject()["chunks"].toInteger();
    const qint64 valid = o["integrity"].toObject()["chunks_valid"].toInteger();
    QVERIFY2(valid > 0, cut.out.constData());
    QCOMPARE(readable, valid);
    QVERIFY(!o["integrity"].toObject()["issues"].toArray().isEmpty());
  }

  void failedProtocolLeavesNoFile() {
    QTemporaryDir dir;
    const QString nss = dir.filePath("nss");
    const QString intact = importSession(dir, "intact.rbsession");
    QVERIFY(!intact.isEmpty());
    const QString out = dir.filePath("protocols");
    QVERIFY(QDir().mkpath(out));

    const QString tampered = dir.filePath("tampered.rbsession");
    QVERIFY(QFile::copy(intact, tampered));
    breakSeal(tampered);
    const QString pdf = out + "/tampered.pdf";
    const Run refused = cli({"protocol", tampered, "--out", pdf, "--sign"}, nss);
    QCOMPARE(refused.status, QProcess::NormalExit);
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains("damaged"), refused.err.constData());
    QCOMPARE(filesIn(out), QStringList());  // no PDF, signed or not, and no temporary file

    // An older protocol at that path stays as it was.
    QFile old(pdf);
    QVERIFY(old.open(QIODevice::WriteOnly));
    old.write("the protocol issued before");
    old.close();
    QCOMPARE(cli({"protocol", tampered, "--out", pdf, "--sign"}, nss).exitCode, 2);
    QCOMPARE(fileBytes(pdf), QByteArray("the protocol issued before"));
    QCOMPARE(filesIn(out), QStringList{"tampered.pdf"});

    // The same on the intact session succeeds, replacing the file, with nothing left beside it.
    const Run issued = cli({"protocol", intact, "--out", pdf, "--sign", "--json"}, nss);
    QVERIFY2(issued.exitCode == 0, issued.err.constData());
    QVERIFY(fileBytes(pdf).startsWith("%PDF"));
    QCOMPARE(filesIn(out), QStringList{"tampered.pdf"});
    QCOMPARE(cli({"verify", pdf, "--no-cert-check"}, nss).exitCode, 0);
  }
};

QTEST_GUILESS_MAIN(TestCliSession)
#include "tst_cli_session.moc"
