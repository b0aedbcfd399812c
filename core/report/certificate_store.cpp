#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <poppler-form.h>

#include "dsp/error.h"
#include "report/signing.h"

namespace rb::report {
namespace {

QString run(const QString& program, const QStringList& args, const QByteArray& input = {}) {
  QProcess p;
  p.start(program, args);
  if (!p.waitForStarted(10000))
    throw rb::Error("CertificateStore: cannot run " + program.toStdString() + " (is it installed?)");
  if (!input.isEmpty()) p.write(input);
  p.closeWriteChannel();
  p.waitForFinished(60000);
  const QString out = QString::fromLocal8Bit(p.readAllStandardOutput() + p.readAllStandardError());
  if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
    throw rb::Error("CertificateStore: " + program.toStdString() + " " + args.join(' ').toStdString() +
                    " failed: " + out.trimmed().toStdString());
  return out;
}

QString safeSubjectText(const QString& text) {
  QString s = text;
  s.replace(QRegularExpression(QStringLiteral("[^\\w .\\-]")), QStringLiteral(" "));
  return s.simplified().left(60);
}

CertificateSummary summarize(const Poppler::CertificateInfo& c) {
  const QString subject = c.subjectInfo(Poppler::CertificateInfo::DistinguishedName);
  const QString issuer = c.issuerInfo(Poppler::CertificateInfo::DistinguishedName);
  return {c.nickName(), subject, issuer, c.validityStart(), c.validityEnd(), c.isSelfSigned() || subject == issuer};
}

}  // namespace

QString defaultNssDirectory() {
  const QString env = qEnvironmentVariable("ROLLBENCH_NSS_DIR");
  if (!env.isEmpty()) return env;
  return QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) + "/rollbench/nss";
}

CertificateStore::CertificateStore(QString directory) : directory_(std::move(directory)) {}

bool CertificateStore::exists() const { return QFile::exists(directory_ + "/cert9.db"); }

void CertificateStore::create() const {
  if (!QDir().mkpath(directory_))
    throw rb::Error("CertificateStore: cannot create " + directory_.toStdString());
  run(QStringLiteral("certutil"), {"-N", "-d", "sql:" + directory_, "--empty-password"});
}

QString CertificateStore::importPkcs12(const QString& p12Path, const QString& password) const {
  if (!exists()) create();
  run(QStringLiteral("pk12util"), {"-i", p12Path, "-d", "sql:" + directory_, "-W", password, "-K", ""});
  const QString listing = run(QStringLiteral("pk12util"), {"-l", p12Path, "-W", password});
  const auto match = QRegularExpression(QStringLiteral("Friendly Name: (.+)")).match(listing);
  return match.hasMatch() ? match.captured(1).trimmed() : QString();
}

CertificateSummary CertificateStore::createTestCertificate(const QString& labName) const {
  QTemporaryDir work;
  const QString key = work.filePath("key.pem"), cert = work.filePath("cert.pem"), p12 = work.filePath("cert.p12");
  // X.509 limits CN and O to 64 characters each (RFC 5280 ub-common-name, ub-organization-name).
  const QString lab = safeSubjectText(labName.isEmpty() ? QStringLiteral("RollBench lab") : labName).left(64);
  run(QStringLiteral("openssl"),
      {"req", "-x509", "-newkey", "rsa:2048", "-nodes", "-sha256", "-days", "825", "-keyout", key, "-out", cert,
       "-subj", "/CN=RollBench TEST certificate (self-signed)/O=" + lab,
       // Its own trust anchor: NSS trusts a self-signed signer only as a CA that may sign itself.
       "-addext", "keyUsage=critical,digitalSignature,nonRepudiation,keyCertSign",
       "-addext", "basicConstraints=critical,CA:TRUE"});
  const QString password = QString::number(QRandomGenerator::system()->generate64(), 36);
  run(QStringLiteral("openssl"), {"pkcs12", "-export", "-inkey", key, "-in", cert, "-name",
                                  kTestCertificateNickname, "-out", p12, "-passout", "pass:" + password});
  importPkcs12(p12, password);
  // Trusted in this database only, so that this lab's own protocols verify here.
  run(QStringLiteral("certutil"), {"-M", "-n", kTestCertificateNickname, "-t", "CT,C,C", "-d", "sql:" + directory_});
  return find(kTestCertificateNickname);
}

void CertificateStore::activate() const {
  // NSS is initialised once per process; poppler refuses (loudly) a second setNSSDir.
  static QString active;
  if (active == directory_) return;
  if (!active.isEmpty())
    throw rb::Error("CertificateStore: NSS already uses " + active.toStdString() + "; cannot switch to " +
                    directory_.toStdString() + " in the same process");
  Poppler::setNSSDir("sql:" + directory_);
  active = directory_;
}

std::vector<CertificateSummary> CertificateStore::signingCertificates() const {
  activate();
  std::vector<CertificateSummary> out;
  for (const auto& c : Poppler::getAvailableSigningCertificates()) out.push_back(summarize(c));
  return out;
}

CertificateSummary CertificateStore::find(const QString& nickname) const {
  const auto all = signingCertificates();
  for (const auto& c : all)
    if (nickname.isEmpty() || c.nickname == nickname) return c;
  throw rb::Error("CertificateStore: no signing certificate" +
                  (nickname.isEmpty() ? std::string() : " '" + nickname.toStdString() + "'") + " in " +
                  directory_.toStdString() + " (import the lab's PKCS#12, or create a test certificate)");
}

}  // namespace rb::report
