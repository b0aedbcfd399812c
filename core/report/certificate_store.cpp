#include <poppler-form.h>
#include <QDir>
#include <QFile>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <cstring>
#include <memory>

#include "dsp/error.h"
#include "report/nss_tools.h"
#include "report/signing.h"

namespace rb::report {
namespace {

QString safeSubjectText(const QString& text) {
  QString s = text;
  s.replace(QRegularExpression(QStringLiteral("[^\\w .\\-]")), QStringLiteral(" "));
  return s.simplified().left(60);
}

CertificateSummary summarize(const Poppler::CertificateInfo& c) {
  const QString subject = c.subjectInfo(Poppler::CertificateInfo::DistinguishedName);
  const QString issuer = c.issuerInfo(Poppler::CertificateInfo::DistinguishedName);
  // Self-signed here means self-issued (subject == issuer). Poppler's isSelfSigned() is not used:
  // for certificates from NSS's list it returns an uninitialised bool (UBSan: "load of value 190"
  // in the copy of this summary).
  return {c.nickName(), subject, issuer, c.validityStart(), c.validityEnd(), subject == issuer};
}

// The nickname of the database's certificate whose subject is `subject` as the NSS tools print
// it ("O=Lab,CN=Signer", quotes included); empty when none.
QString nicknameOfSubject(const QString& directory, const QString& subject) {
  const QString list = runTool(QStringLiteral("certutil"), {"-L", "-d", "sql:" + directory});
  static const QRegularExpression row(
      QStringLiteral("^(\\S[^\\n]*\\S)[ \\t]+[^\\s,]*,[^\\s,]*,[^\\s,]*$"),
      QRegularExpression::MultilineOption);
  for (auto it = row.globalMatch(list); it.hasNext();) {
    const QString nickname = it.next().captured(1);
    const QString certificate =
        runTool(QStringLiteral("certutil"), {"-L", "-d", "sql:" + directory, "-n", nickname});
    if (certificate.contains("Subject: " + subject)) return nickname;
  }
  return {};
}

}  // namespace

QString defaultNssDirectory() {
  const QString env = qEnvironmentVariable("ROLLBENCH_NSS_DIR");
  if (!env.isEmpty()) return env;
  return QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) + "/rollbench/nss";
}

CertificateStore::CertificateStore(QString directory) : directory_(std::move(directory)) {}

bool CertificateStore::exists() const {
  return QFile::exists(directory_ + "/cert9.db");
}

Password Password::fromText(const QString& text) {
  Password p;
  p.utf8_ = text.toUtf8();
  return p;
}

Password Password::fromFile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw rb::Error(path.toStdString() + ": cannot read the password file (" +
                    file.errorString().toStdString() + ")");
  Password p;
  p.utf8_ = file.readLine();
  while (p.utf8_.endsWith('\n') || p.utf8_.endsWith('\r')) p.utf8_.chop(1);
  return p;
}

bool CertificateStore::needsPassword() const {
  return !CertificateStore(directory_).unlocks();
}

bool CertificateStore::unlocks() const {
  if (!exists()) return true;
  std::unique_ptr<SecretFile> secret;
  try {  // lists the keys when unlocked; "no keys found" is unlocked too
    runTool(QStringLiteral("certutil"), QStringList{"-K", "-d", "sql:" + directory_} +
                                            passwordFileArgs(password_, "-f", secret));
    return true;
  } catch (const rb::Error& e) {
    return !QString::fromUtf8(e.what()).contains(QLatin1String("authenticate"));
  }
}

void CertificateStore::create() const {
  if (!QDir().mkpath(directory_))
    throw rb::Error("CertificateStore: cannot create " + directory_.toStdString());
  std::unique_ptr<SecretFile> secret;
  const QStringList password = passwordFileArgs(password_, "-f", secret);
  runTool(QStringLiteral("certutil"),
          QStringList{"-N", "-d", "sql:" + directory_} +
              (password.isEmpty() ? QStringList{"--empty-password"} : password));
}

QString CertificateStore::importPkcs12(const QString& p12Path, const Password& p12Password) const {
  if (!exists()) create();
  // A PKCS#12 file without a password: -W "" (an empty argument, no secret in it).
  std::unique_ptr<SecretFile> p12Secret, dbSecret;
  const QStringList p12Args = p12Password.isEmpty()
                                  ? QStringList{"-W", ""}
                                  : passwordFileArgs(p12Password, "-w", p12Secret);
  runTool(QStringLiteral("pk12util"), QStringList{"-i", p12Path, "-d", "sql:" + directory_} +
                                          p12Args + passwordFileArgs(password_, "-k", dbSecret));
  const QString listing = runTool(QStringLiteral("pk12util"), QStringList{"-l", p12Path} + p12Args);
  const auto named = QRegularExpression(QStringLiteral("Friendly Name: (.+)")).match(listing);
  if (named.hasMatch()) return named.captured(1).trimmed();
  // A file without a friendly name: NSS named its certificate on the first import; find it by
  // the subject of the certificate that has the key.
  const auto subject =
      QRegularExpression(QStringLiteral("has private key\\):[\\s\\S]*?Subject: (\"[^\n]+\")"))
          .match(listing);
  const QString nickname =
      subject.hasMatch() ? nicknameOfSubject(directory_, subject.captured(1)) : QString();
  if (nickname.isEmpty())
    throw rb::Error(p12Path.toStdString() + ": imported, but its certificate is not found in " +
                    directory_.toStdString());
  return nickname;
}

QString importPkcs12(const QString& p12Path, const Password& p12Password, const QString& nssDir,
                     const Password& dbPassword) {
  CertificateStore store(nssDir);
  store.setPassword(dbPassword);
  return store.importPkcs12(p12Path, p12Password);
}

CertificateSummary CertificateStore::createTestCertificate(const QString& labName) const {
  QTemporaryDir work;
  const QString key = work.filePath("key.pem"), cert = work.filePath("cert.pem"),
                p12 = work.filePath("cert.p12");
  // X.509 limits CN and O to 64 characters each (RFC 5280 ub-common-name, ub-organization-name).
  const QString lab =
      safeSubjectText(labName.isEmpty() ? QStringLiteral("RollBench lab") : labName).left(64);
  runTool(
      QStringLiteral("openssl"),
      {"req", "-x509", "-newkey", "rsa:2048", "-nodes", "-sha256", "-days", "825", "-keyout", key,
       "-out", cert, "-subj", "/CN=RollBench TEST certificate (self-signed)/O=" + lab,
       // Its own trust anchor: NSS trusts a self-signed signer only as a CA that may sign itself.
       "-addext", "keyUsage=critical,digitalSignature,nonRepudiation,keyCertSign", "-addext",
       "basicConstraints=critical,CA:TRUE"});
  const auto password =
      Password::fromText(QString::number(QRandomGenerator::system()->generate64(), 36));
  const SecretFile p12Secret(password);
  runTool(QStringLiteral("openssl"),
          {"pkcs12", "-export", "-inkey", key, "-in", cert, "-name", kTestCertificateNickname,
           "-out", p12, "-passout", "file:" + p12Secret.path()});
  importPkcs12(p12, password);
  // Trusted in this database only, so that this lab's own protocols verify here.
  std::unique_ptr<SecretFile> dbSecret;
  runTool(QStringLiteral("certutil"), QStringList{"-M", "-n", kTestCertificateNickname, "-t",
                                                  "CT,C,C", "-d", "sql:" + directory_} +
                                          passwordFileArgs(password_, "-f", dbSecret));
  return find(kTestCertificateNickname);
}

void CertificateStore::activate() const {
  // NSS asks for the database's password through poppler's callback, again and again while it is
  // given one: offer it once per operation, so that a wrong password fails instead of looping.
  static QByteArray password;
  static bool offered = false;
  password = password_.utf8();
  offered = false;
  Poppler::setNSSPasswordCallback([](const char*) -> char* {
    if (offered || password.isEmpty()) return nullptr;
    offered = true;
    return strdup(password.constData());  // NSS frees it
  });
  // NSS is initialised once per process; poppler refuses (loudly) a second setNSSDir.
  static QString active;
  if (active == directory_) return;
  if (!active.isEmpty())
    throw rb::Error("CertificateStore: NSS already uses " + active.toStdString() +
                    "; cannot switch to " + directory_.toStdString() + " in the same process");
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
                  (nickname.isEmpty() ? std::string() : " '" + nickname.toStdString() + "'") +
                  " in " + directory_.toStdString() +
                  " (import the lab's PKCS#12, or create a test certificate)");
}

}  // namespace rb::report
