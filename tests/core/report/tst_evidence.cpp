// Evidence that holds together, with real NSS keys: a protocol verified against its own session
// passes, against another session or after a forged sample edit (CRCs, digest, chain and seal
// recomputed) fails; a signed session passes `session verify` and rejects the same forgery.
// The NSS database has a password, and every NSS/OpenSSL tool RollBench starts (here and in the
// CLI children) runs through a logging wrapper: the password is in none of their command lines
// or environments.
#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "report/evidence.h"
#include "report/preview.h"
#include "report/protocol.h"
#include "session/session_review.h"
#include "session_fixture.h"
#include "session_forgery.h"
#include "tool_log.h"

using namespace rb;

namespace {

constexpr const char* kSecret = "Lab-Secret-7f3a9c";

struct CliRun {
  int exitCode = -1;
  QString output;
};

}  // namespace

class EvidenceTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  QString session_, other_, pdf_;
  QString path(const QString& name) const { return dir_.filePath(name); }
  QString nss() const { return path("nss"); }
  QString copy(const QString& from, const QString& name) const;
  QString record(const QString& name, unsigned seed) const;
  CliRun cli(const QStringList& args) const;
  void installToolWrappers() const;

 private slots:
  void initTestCase();
  void protocolStatesItsData();
  void protocolVerifiesAgainstItsOwnSession();
  void protocolFailsAgainstAnotherSession();
  void protocolFailsAfterAForgedSampleEdit();
  void signedSessionVerifiesAndRejectsTheForgery();
  void sessionSignedOnRequestNamesItsSigner();
  void laterReanalysisKeepsTheProtocolCheckable();
  void noPasswordOnAnyCommandLineOrEnvironment();
};

QString EvidenceTest::copy(const QString& from, const QString& name) const {
  QFile::remove(path(name));
  if (!QFile::copy(from, path(name))) qFatal("cannot copy %s", qPrintable(from));
  QFile(path(name)).setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
  return path(name);
}

QString EvidenceTest::record(const QString& name, unsigned seed) const {
  const auto rec = session::testing::makeRecording(120, 20, 0.1, seed);
  auto w = session::SessionWriter::create(path(name), session::testing::exampleMetadata());
  const auto ref = w->addStream({"stand", session::StreamRole::Reference, "deg", "sim", 20});
  const auto dev = w->addStream({"sensor", session::StreamRole::Device, "deg", "sim", 20});
  const auto run =
      w->beginRun(session::RunKind::Dynamic, "dynamic", {}, rec.reference.time_s.front());
  w->append(ref, rec.reference.time_s, rec.reference.value);
  w->append(dev, rec.device.time_s, rec.device.value);
  w->endRun(run, session::RunStatus::Completed, rec.device.time_s.back());
  w->close();
  if (w->failed()) qFatal("%s", qPrintable(w->failure()));
  session::reanalyze(path(name), run, {}, "A. Operator", "initial analysis");
  return path(name);
}

CliRun EvidenceTest::cli(const QStringList& args) const {
  QProcess p;
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start(ROLLBENCH_CLI, args);
  if (!p.waitForFinished(120000))
    qFatal("rollbench-cli %s did not finish", qPrintable(args.join(' ')));
  return {p.exitCode(), QString::fromLocal8Bit(p.readAll())};
}

// certutil, pk12util, cmsutil and openssl first on PATH: each logs its argv and environment,
// then runs the real tool.
void EvidenceTest::installToolWrappers() const {
  QVERIFY(test::installToolLog(path("bin"), path("tools.log"),
                               {"certutil", "pk12util", "cmsutil", "openssl"}));
}

void EvidenceTest::initTestCase() {
  installToolWrappers();
  QFile secret(path("db-password"));
  QVERIFY(secret.open(QIODevice::WriteOnly));
  secret.write(QByteArray(kSecret) + "\n");
  secret.close();
  report::CertificateStore store(nss());
  store.setPassword(report::Password::fromFile(path("db-password")));
  store.create();
  store.createTestCertificate("Motion Test Lab");
  session_ = record("own.rbsession", 11);
  other_ = record("other.rbsession", 12);
  report::IssueOptions o;
  o.nssDirectory = nss();
  o.password = store.password();
  o.sign = true;
  pdf_ = path("own.pdf");
  const auto issued = report::issueProtocol(session_, pdf_, o);
  QVERIFY(issued.isSigned);
}

void EvidenceTest::protocolStatesItsData() {
  const session::SessionReader reader(session_);
  const auto stated = report::readProtocolRecords(pdf_);
  QVERIFY(stated);
  QCOMPARE(stated->sessionId, reader.metadata().sessionId);
  QCOMPARE(stated->sessionFile, QStringLiteral("own.rbsession"));
  QCOMPARE(stated->analysesThrough, qint64(1));
  QCOMPARE(stated->contentSha256,
           reader.contentDigest());  // signing the protocol changed no evidence
  QFile f(pdf_);
  QVERIFY(f.open(QIODevice::ReadOnly));
  const QString text = report::pageTexts(f.readAll()).join(' ').simplified();
  QVERIFY(text.contains("Technical records"));
  QVERIFY(text.contains(reader.metadata().sessionId));
  QString groups;
  for (int i = 0; i < 64; i += 16) groups += stated->contentSha256.mid(i, 16) + ' ';
  QVERIFY2(text.contains(groups.trimmed()), "all 64 hex digits of the digest are printed");
  QVERIFY(text.contains("revision 1 (analysis 1)"));
}

void EvidenceTest::protocolVerifiesAgainstItsOwnSession() {
  const auto r = cli({"verify", pdf_, "--session", session_, "--nss", nss()});
  QVERIFY2(r.exitCode == 0, qPrintable(r.output));
  QVERIFY(r.output.contains("the data this protocol was computed from"));
  QVERIFY(r.output.contains("self-signed test certificate: identity not established"));
  QVERIFY(!r.output.contains("trusted by the lab's NSS database"));
}

void EvidenceTest::protocolFailsAgainstAnotherSession() {
  const auto r = cli({"verify", pdf_, "--session", other_, "--nss", nss()});
  QCOMPARE(r.exitCode, 1);
  QVERIFY2(
      r.output.contains("the session's data differs from the data this protocol was computed from"),
      qPrintable(r.output));
}

void EvidenceTest::protocolFailsAfterAForgedSampleEdit() {
  const QString forged = copy(session_, "forged.rbsession");
  session::testing::forgeSample(forged, 0.5);
  QVERIFY(session::SessionReader(forged).verify().ok());  // the keyless checks all hold
  const auto r = cli({"verify", pdf_, "--session", forged, "--nss", nss()});
  QCOMPARE(r.exitCode, 1);
  QVERIFY2(
      r.output.contains("the session's data differs from the data this protocol was computed from"),
      qPrintable(r.output));
}

void EvidenceTest::signedSessionVerifiesAndRejectsTheForgery() {
  const auto good = cli({"session", "verify", session_, "--nss", nss(), "--require-signature"});
  QVERIFY2(good.exitCode == 0, qPrintable(good.output));
  QVERIFY(good.output.contains("RollBench TEST certificate"));
  for (bool rewriteSigned : {false, true}) {
    const QString forged = copy(session_, "forged-signed.rbsession");
    session::testing::forgeSample(forged, 0.5, rewriteSigned);
    QVERIFY(session::SessionReader(forged).verify().ok());
    const auto r = cli({"session", "verify", forged, "--nss", nss()});
    QVERIFY2(r.exitCode == 1, qPrintable(r.output));
    QVERIFY(r.output.contains(rewriteSigned ? "the CMS signature does not hold"
                                            : "differs from the data that was signed"));
  }
}

void EvidenceTest::sessionSignedOnRequestNamesItsSigner() {
  const QString s = copy(other_, "signed-on-request.rbsession");
  const auto unsignedRun = cli({"session", "verify", s, "--nss", nss(), "--require-signature"});
  QCOMPARE(unsignedRun.exitCode, 1);
  const QByteArray before = [&] {
    QFile f(s);
    f.open(QIODevice::ReadOnly);
    return f.readAll();
  }();
  const auto sign =
      cli({"session", "sign", s, "--nss", nss(), "--password-file", path("db-password")});
  QVERIFY2(sign.exitCode == 0, qPrintable(sign.output));
  const auto verify =
      cli({"session", "verify", s, "--nss", nss(), "--require-signature", "--json"});
  QVERIFY2(verify.exitCode == 0, qPrintable(verify.output));
  QVERIFY(verify.output.contains("\"signer\":\"CN = RollBench TEST certificate (self-signed)"));
  // Reading (verify) never changes the file; signing changed only records, not the evidence.
  const QByteArray afterSign = [&] {
    QFile f(s);
    f.open(QIODevice::ReadOnly);
    return f.readAll();
  }();
  cli({"session", "verify", s, "--nss", nss()});
  QFile f(s);
  QVERIFY(f.open(QIODevice::ReadOnly));
  QCOMPARE(f.readAll(), afterSign);
  QVERIFY(before != afterSign);
  QCOMPARE(session::SessionReader(s).contentDigest(),
           session::SessionReader(other_).contentDigest());
}

void EvidenceTest::laterReanalysisKeepsTheProtocolCheckable() {
  const QString s = copy(session_, "revised.rbsession");
  const auto run = session::SessionReader(s).lastRun(session::RunKind::Dynamic);
  session::DynamicParameters p;
  p.analysis.window = dsp::LagWindow::Parzen;
  session::reanalyze(s, run->id, p, "QA: B. Reviewer", "Parzen check");
  const auto r = cli({"verify", pdf_, "--session", s, "--nss", nss()});
  QVERIFY2(r.exitCode == 0, qPrintable(r.output));
  // The signature covers the data through analysis 1, which revision 2 left as it was.
  const auto v = cli({"session", "verify", s, "--nss", nss(), "--require-signature"});
  QVERIFY2(v.exitCode == 0, qPrintable(v.output));
}

void EvidenceTest::noPasswordOnAnyCommandLineOrEnvironment() {
  // A PKCS#12 import with its password from a file too.
  QVERIFY(QProcess::execute("openssl", {"req", "-x509", "-newkey", "rsa:2048", "-nodes", "-sha256",
                                        "-days", "30", "-keyout", path("lab.key"), "-out",
                                        path("lab.pem"), "-subj", "/CN=Lab signer/O=Lab", "-addext",
                                        "keyUsage=critical,digitalSignature,nonRepudiation"}) == 0);
  QFile p12Secret(path("p12-password"));
  QVERIFY(p12Secret.open(QIODevice::WriteOnly));
  p12Secret.write("P12-Secret-1d2e\n");
  p12Secret.close();
  QVERIFY(
      QProcess::execute("openssl", {"pkcs12", "-export", "-inkey", path("lab.key"), "-in",
                                    path("lab.pem"), "-name", "lab-signer", "-out", path("lab.p12"),
                                    "-passout", "file:" + path("p12-password")}) == 0);
  const QString nickname =
      report::importPkcs12(path("lab.p12"), report::Password::fromFile(path("p12-password")), nss(),
                           report::Password::fromFile(path("db-password")));
  QCOMPARE(nickname, QStringLiteral("lab-signer"));
  QFile log(path("tools.log"));
  QVERIFY(log.open(QIODevice::ReadOnly));
  const QByteArray everything = log.readAll();
  for (const char* tool : {"certutil", "pk12util", "cmsutil"})
    QVERIFY2(everything.contains(tool), tool);
  QVERIFY(everything.contains("-k ") || everything.contains("-f "));  // the password went as a file
  QVERIFY2(!everything.contains(kSecret),
           "the database password appears in a child's argv or environment");
  QVERIFY2(!everything.contains("P12-Secret-1d2e"),
           "the PKCS#12 password appears in a child's argv or environment");
}

QTEST_MAIN(EvidenceTest)
#include "tst_evidence.moc"
