// rollbench-cli demo, the README's main job: the complete simulated test on the emulator's
// pseudo-terminals through the serial drivers must leave a session and a signed protocol that
// verify, with sigma inside its CI and the linearity table on the paper's 12 grid points.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

namespace {

struct Run {
  int exitCode;
  QByteArray out, err;
};

Run run(const QString& program, const QStringList& args, const QString& nssDir, int timeout_ms) {
  QProcess p;
  auto env = QProcessEnvironment::systemEnvironment();
  env.insert("ROLLBENCH_NSS_DIR", nssDir);  // never the user's own certificate database
  p.setProcessEnvironment(env);
  p.start(program, args);
  p.waitForFinished(timeout_ms);
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
          p.readAllStandardError()};
}

}  // namespace

class TestDemo : public QObject {
  Q_OBJECT
 private slots:
  void completeSimulatedTest() {
    QTemporaryDir dir;
    const QString nss = dir.filePath("nss");
    const auto demo =
        run(ROLLBENCH_CLI, {"demo", "--out", dir.filePath("out"), "--json"}, nss, 600000);
    QVERIFY2(demo.exitCode == 0, demo.err.constData());
    const QJsonObject o = QJsonDocument::fromJson(demo.out).object();
    for (const char* key :
         {"error_rms_deg", "error_rms_ci95_deg", "linearity", "verdict", "session", "protocol"})
      QVERIFY2(o.contains(key), key);

    const double sigma = o["error_rms_deg"].toDouble();
    const auto ci = o["error_rms_ci95_deg"].toArray();
    QVERIFY2(ci.at(0).toDouble() < sigma && sigma < ci.at(1).toDouble(), demo.out.constData());
    // The paper-like inclinometer preset: a dynamic error of a few tenths of a degree.
    QVERIFY2(sigma > 0.05 && sigma < 1.0, demo.out.constData());

    const auto points = o["linearity"].toArray();
    QCOMPARE(points.size(), 12);
    QSet<QString> grid;
    for (const auto& p : points) {
      const auto q = p.toObject();
      grid.insert(
          QString("%1/%2").arg(q["period_s"].toDouble()).arg(q["amplitude_deg"].toDouble()));
      QVERIFY(q["gain"].toDouble() > 0.5 && q["gain"].toDouble() < 1.1);
    }
    QCOMPARE(grid.size(), 12);  // 3, 5, 7, 10 s x 2, 5, 10 deg
    QVERIFY(QStringList({"pass", "fail", "inconclusive"}).contains(o["verdict"].toString()));

    const QString session = o["session"].toString(), protocol = o["protocol"].toString();
    QVERIFY(session.endsWith(".rbsession") && QFileInfo::exists(session));
    QVERIFY(protocol.endsWith(".pdf") && QFileInfo::exists(protocol));
    QCOMPARE(run(ROLLBENCH_CLI, {"session", "verify", session}, nss, 60000).exitCode, 0);
    const auto verify = run(ROLLBENCH_CLI, {"verify", protocol}, nss, 60000);
    QVERIFY2(verify.exitCode == 0, verify.out + verify.err);
    const QString pdfsig = QStandardPaths::findExecutable("pdfsig");
    if (!pdfsig.isEmpty()) {
      const auto sig = run(pdfsig, {"-nocert", protocol}, nss, 60000);
      QVERIFY2(sig.out.contains("Signature is Valid"), sig.out.constData());
    }
  }
};

QTEST_GUILESS_MAIN(TestDemo)
#include "tst_demo.moc"
