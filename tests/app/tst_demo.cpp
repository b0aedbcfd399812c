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
#include <cmath>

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
    // The "paper-inclinometer" preset (hardware/sim/sensor_model.cpp): y = K lag(x(t - d)) +
    // noise with K = 0.996, a 10 Hz first-order lag, d = 0.2 s and 0.05 deg white noise. The
    // noise alone is a floor of 0.05 deg; the delay adds (2 pi f d)^2 x^2 at every frequency, for
    // the LMG1903 roll (significant amplitude ~2.2 deg, 2 sigma_x; peak period ~15 s) all at its
    // peak (2 pi 0.2 / 15 s)^2 (1.09 deg)^2: sigma = sqrt(0.05^2 + 0.091^2) = 0.104; the part of
    // the spectrum below the peak can lower that by a few per cent, hence 0.95 of it.
    // The ceiling: the whole motion delayed by d + tau (0.216 s) at the roll band's upper edge
    // (0.2 Hz, above which the record holds < 5 % of its variance): sqrt(0.05^2 + 0.30^2) = 0.30.
    QVERIFY2(sigma > 0.104 * 0.95 && sigma < 0.30, demo.out.constData());

    const auto points = o["linearity"].toArray();
    QCOMPARE(points.size(), 12);
    QSet<QString> grid;
    double gainSum = 0.0;
    for (const auto& p : points) {
      const auto q = p.toObject();
      grid.insert(
          QString("%1/%2").arg(q["period_s"].toDouble()).arg(q["amplitude_deg"].toDouble()));
      gainSum += q["gain"].toDouble();
    }
    QCOMPARE(grid.size(), 12);  // 3, 5, 7, 10 s x 2, 5, 10 deg
    // K = 0.996 / sqrt(1 + (f / 10 Hz)^2): 0.9955 .. 0.9960 over the grid's periods. Over the 12
    // runs the white noise (0.05 deg per sample at 50 Hz, 8 cycles) leaves the mean within
    // ~4e-4 (1 sigma): 2e-3 is 5 sigma.
    QVERIFY2(std::abs(gainSum / 12.0 - 0.9958) < 2e-3, qPrintable(QString::number(gainSum / 12.0)));
    QVERIFY(std::abs(o["gain_mean"].toDouble() - gainSum / 12.0) < 1e-12);
    // Only "pass" and "fail" can come out of a complete run; a failed linearity fails it.
    const QString verdict = o["verdict"].toString();
    QVERIFY2(verdict == "pass" || verdict == "fail", qPrintable(verdict));
    if (!o["linearity_pass"].toBool()) QCOMPARE(verdict, QString("fail"));

    const QString session = o["session"].toString(), protocol = o["protocol"].toString();
    QVERIFY(session.endsWith(".rbsession") && QFileInfo::exists(session));
    QVERIFY(protocol.endsWith(".pdf") && QFileInfo::exists(protocol));
    QCOMPARE(run(ROLLBENCH_CLI, {"session", "verify", session}, nss, 60000).exitCode, 0);
    const auto verify = run(ROLLBENCH_CLI, {"verify", protocol}, nss, 60000);
    QVERIFY2(verify.exitCode == 0, verify.out + verify.err);
    // poppler-utils is in scripts/setup.sh: a missing pdfsig is a broken setup, not a skip.
    const QString pdfsig = QStandardPaths::findExecutable("pdfsig");
    QVERIFY2(!pdfsig.isEmpty(), "pdfsig not found (poppler-utils, scripts/setup.sh)");
    const auto sig = run(pdfsig, {"-nocert", protocol}, nss, 60000);
    QVERIFY2(sig.out.contains("Signature is Valid"), sig.out.constData());
  }
};

QTEST_GUILESS_MAIN(TestDemo)
#include "tst_demo.moc"
