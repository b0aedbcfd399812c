// The detached CMS signature of a session's content digest (evidence.h), made and checked with
// NSS's cmsutil against the lab's database: the same key and the same trust as the PDF.
#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>

#include "dsp/error.h"
#include "report/evidence.h"
#include "report/nss_tools.h"
#include "session/session_writer.h"

namespace rb::report {
namespace {

constexpr const char* kSignAction = "session.sign";

void writeFile(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
    throw rb::Error(path.toStdString() + ": cannot write (" + f.errorString().toStdString() + ")");
}

qint64 newestAnalysis(const session::SessionReader& s) {
  qint64 id = 0;
  for (const auto& a : s.analyses()) id = std::max(id, a.id);
  return id;
}

// The signed content is the digest itself: its 64 lowercase hex digits, ASCII, no line end.
QByteArray cmsSign(const QString& digest, const CertificateStore& store, const QString& nickname) {
  QTemporaryDir work;
  const QString content = work.filePath("content"), signature = work.filePath("signature.der");
  writeFile(content, digest.toLatin1());
  std::unique_ptr<SecretFile> secret;
  runTool(QStringLiteral("cmsutil"),
          QStringList{"-S", "-N", nickname, "-T", "-G", "-H", "SHA256", "-Y", "NONE", "-d",
                      "sql:" + store.directory(), "-i", content, "-o", signature} +
              passwordFileArgs(store.password(), "-f", secret));
  QFile f(signature);
  if (!f.open(QIODevice::ReadOnly) || f.size() == 0)
    throw rb::Error("cmsutil made no signature with '" + nickname.toStdString() + "'");
  return f.readAll();
}

// NSS's verdict on the signature (status and signer id) and the signer's subject and issuer.
void cmsVerify(const QByteArray& cms, SessionSignature& s, const CertificateStore& store) {
  QTemporaryDir work;
  const QString content = work.filePath("content"), signature = work.filePath("signature.der");
  writeFile(content, s.contentSha256.toLatin1());
  writeFile(signature, cms);
  const QString out = runTool(
      QStringLiteral("cmsutil"),
      {"-D", "-c", content, "-n", "-h", "2", "-d", "sql:" + store.directory(), "-i", signature});
  s.status = QRegularExpression(QStringLiteral("signer0\\.status=(\\w+)")).match(out).captured(1);
  const QString certs = runTool(QStringLiteral("openssl"), {"pkcs7", "-inform", "DER", "-in",
                                                            signature, "-print_certs", "-noout"});
  const QString subject =
      QRegularExpression(QStringLiteral("subject=(.*)")).match(certs).captured(1).trimmed();
  const QString issuer =
      QRegularExpression(QStringLiteral("issuer=(.*)")).match(certs).captured(1).trimmed();
  if (!subject.isEmpty()) s.signer = subject;
  s.selfSigned = !subject.isEmpty() && subject == issuer;
  // NSS checks the certificate first: "not trusted" leaves the signature itself unverified.
  s.signatureValid = s.status == QLatin1String("GoodSignature");
  s.certificateTrusted = s.signatureValid;
}

SessionSignature checkEntry(const session::AuditEntry& e, const session::SessionReader& session,
                            const CertificateStore& store) {
  const QJsonObject d = QJsonDocument::fromJson(e.detail.toUtf8()).object();
  SessionSignature s{e.id,
                     e.timeUtc,
                     d.value("signer").toString(),
                     d.value("content_sha256").toString(),
                     d.value("analyses_through").toInteger(),
                     false,
                     false,
                     false,
                     false,
                     {},
                     {}};
  s.digestMatches = session.recomputeContentDigest(s.analysesThrough) == s.contentSha256;
  if (!s.digestMatches)
    s.problems
        << QCoreApplication::translate(
               "rb::report",
               "the data differs from the data that was signed (content digest now %1, signed %2)")
               .arg(session.recomputeContentDigest(s.analysesThrough), s.contentSha256);
  if (!store.exists()) {
    s.problems << QCoreApplication::translate(
                      "rb::report", "no NSS database at %1 to check the signature against")
                      .arg(store.directory());
    return s;
  }
  cmsVerify(QByteArray::fromBase64(d.value("cms").toString().toLatin1()), s, store);
  if (s.status == QLatin1String("SigningCertNotTrusted"))
    s.problems << QCoreApplication::translate(
                      "rb::report",
                      "the signer's certificate is not trusted by the NSS database %1")
                      .arg(store.directory());
  else if (!s.signatureValid)
    s.problems << QCoreApplication::translate("rb::report",
                                              "the CMS signature does not hold (NSS: %1)")
                      .arg(s.status.isEmpty() ? "unreadable" : s.status);
  return s;
}

}  // namespace

SessionSignature signSession(const QString& sessionPath, const CertificateStore& store,
                             const QString& nickname) {
  const CertificateSummary certificate = store.find(nickname);
  QString digest;
  qint64 through = 0;
  {
    const session::SessionReader reader(sessionPath);
    through = newestAnalysis(reader);
    digest = reader.recomputeContentDigest(through);
    const QString stored = reader.contentDigest();
    if (!stored.isEmpty() && reader.contentDigestAnalysesThrough() == through && stored != digest)
      throw rb::Error(sessionPath.toStdString() +
                      ": refusing to sign: the data differs from the data recorded when "
                      "the session was closed (rollbench-cli session verify says where)");
  }
  const QByteArray cms = cmsSign(digest, store, certificate.nickname);
  const QJsonObject detail{{"content_sha256", digest},
                           {"analyses_through", through},
                           {"signer", certificate.subject},
                           {"cms", QString::fromLatin1(cms.toBase64())}};
  auto writer = session::SessionWriter::openForAppend(sessionPath);
  writer->audit(QString::fromLatin1(kSignAction),
                QString::fromUtf8(QJsonDocument(detail).toJson(QJsonDocument::Compact)));
  writer->close();
  if (writer->failed())
    throw rb::Error(sessionPath.toStdString() + ": " + writer->failure().toStdString());
  const session::SessionReader reader(sessionPath);
  return verifySessionSignatures(reader, store).back();
}

std::vector<SessionSignature> verifySessionSignatures(const session::SessionReader& session,
                                                      const CertificateStore& store) {
  std::vector<SessionSignature> out;
  for (const auto& e : session.audit())
    if (e.action == QLatin1String(kSignAction)) out.push_back(checkEntry(e, session, store));
  return out;
}

}  // namespace rb::report
