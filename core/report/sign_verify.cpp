#include <poppler-form.h>
#include <poppler-qt6.h>
#include <QCoreApplication>
#include <QFile>
#include <memory>

#include "dsp/error.h"
#include "report/signing.h"

namespace rb::report {
namespace {

QString signatureStatusText(Poppler::SignatureValidationInfo::SignatureStatus s) {
  using S = Poppler::SignatureValidationInfo;
  switch (s) {
    case S::SignatureValid:
      return QStringLiteral("valid");
    case S::SignatureInvalid:
      return QStringLiteral("invalid");
    case S::SignatureDigestMismatch:
      return QStringLiteral("digest mismatch: the document was changed after signing");
    case S::SignatureDecodingError:
      return QStringLiteral("the signature cannot be decoded");
    case S::SignatureGenericError:
      return QStringLiteral("the signature could not be verified");
    case S::SignatureNotFound:
      return QStringLiteral("signature not found");
    case S::SignatureNotVerified:
      return QStringLiteral("not verified");
  }
  return QStringLiteral("unknown");
}

QString certificateStatusText(Poppler::SignatureValidationInfo::CertificateStatus s) {
  using S = Poppler::SignatureValidationInfo;
  switch (s) {
    case S::CertificateTrusted:
      return QStringLiteral("trusted");
    case S::CertificateUntrustedIssuer:
      return QStringLiteral("untrusted issuer");
    case S::CertificateUnknownIssuer:
      return QStringLiteral("unknown issuer");
    case S::CertificateRevoked:
      return QStringLiteral("revoked");
    case S::CertificateExpired:
      return QStringLiteral("expired");
    case S::CertificateGenericError:
      return QStringLiteral("could not be verified");
    case S::CertificateNotVerified:
      return QStringLiteral("not verified");
  }
  return QStringLiteral("unknown");
}

}  // namespace

void signPdf(const QString& input, const QString& output, const CertificateStore& store,
             const SignOptions& o) {
  if (input == output)
    throw rb::Error("signPdf(): the output must be another file than " + input.toStdString());
  const CertificateSummary certificate = store.find(o.nickname);
  std::unique_ptr<Poppler::Document> doc(Poppler::Document::load(input));
  if (!doc || doc->isLocked())
    throw rb::Error("signPdf(): " + input.toStdString() + " is not a readable PDF");
  QFile::remove(output);
  std::unique_ptr<Poppler::PDFConverter> converter(doc->pdfConverter());
  converter->setOutputFileName(output);
  converter->setPDFOptions(converter->pdfOptions() | Poppler::PDFConverter::WithChanges);
  Poppler::PDFConverter::NewSignatureData data;
  data.setCertNickname(certificate.nickname);
  data.setPassword(QString::fromUtf8(store.password().utf8()));
  data.setPage(o.page >= 0 ? o.page : doc->numPages() - 1);
  data.setBoundingRectangle(o.box);
  data.setSignatureText(o.signatureText.isEmpty() ? certificate.subject : o.signatureText);
  data.setReason(o.reason);
  data.setLocation(o.location);
  data.setFontSize(6);
  data.setFieldPartialName(QStringLiteral("RollBenchSignature"));
  if (!converter->sign(data))
    throw rb::Error("signPdf(): poppler could not sign " + input.toStdString() + " with '" +
                    certificate.nickname.toStdString() + "' (error " +
                    std::to_string(converter->lastError()) +
                    "; poppler 22.12 signs with RSA keys only)");
}

QString trustText(bool selfSigned, bool trusted, const QString& status) {
  if (selfSigned)
    return QCoreApplication::translate("rb::report",
                                       "self-signed test certificate: identity not established");
  if (trusted)
    return QCoreApplication::translate("rb::report", "trusted by the lab's NSS database");
  return QCoreApplication::translate("rb::report", "not trusted by the lab's NSS database (%1)")
      .arg(status);
}

bool VerificationResult::ok() const {
  return loaded && signaturePresent && signatureValid && coversWholeDocument &&
         (!certificateChecked || certificateTrusted);
}

VerificationResult verifyPdf(const QString& path, const CertificateStore& store,
                             bool checkCertificate) {
  store.activate();
  VerificationResult r;
  std::unique_ptr<Poppler::Document> doc(Poppler::Document::load(path));
  r.loaded = doc && !doc->isLocked();
  if (!r.loaded) {
    r.problems << QStringLiteral("%1 is not a readable PDF").arg(path);
    return r;
  }
  const auto signatures = doc->signatures();
  r.signaturePresent = !signatures.empty();
  if (!r.signaturePresent) {
    r.problems << QStringLiteral("the document carries no signature");
    return r;
  }
  // OCSP stays on: poppler 22.12 reports every certificate as "generic error" when validating with
  // ValidateWithoutOCSPRevocationCheck (pdfsig -no-ocsp shows the same). A certificate without an
  // OCSP address (the test certificate) causes no network access.
  int options = 0;
  if (checkCertificate) options |= Poppler::FormFieldSignature::ValidateVerifyCertificate;
  const auto info = signatures.back()->validate(
      static_cast<Poppler::FormFieldSignature::ValidateOptions>(options));
  r.signatureValid = info.signatureStatus() == Poppler::SignatureValidationInfo::SignatureValid;
  r.signatureStatus = signatureStatusText(info.signatureStatus());
  r.coversWholeDocument = info.signsTotalDocument();
  r.certificateChecked = checkCertificate;
  r.certificateTrusted =
      info.certificateStatus() == Poppler::SignatureValidationInfo::CertificateTrusted;
  r.certificateStatus = checkCertificate ? certificateStatusText(info.certificateStatus())
                                         : QStringLiteral("not checked");
  r.signer = info.signerSubjectDN().isEmpty() ? info.signerName() : info.signerSubjectDN();
  r.signingTime = QDateTime::fromSecsSinceEpoch(info.signingTime(), Qt::UTC).toString(Qt::ISODate);
  r.reason = info.reason();
  const auto certificate = info.certificateInfo();
  r.selfSigned = certificate.isSelfSigned() ||
                 certificate.subjectInfo(Poppler::CertificateInfo::DistinguishedName) ==
                     certificate.issuerInfo(Poppler::CertificateInfo::DistinguishedName);
  r.trust = checkCertificate ? trustText(r.selfSigned, r.certificateTrusted, r.certificateStatus)
                             : r.certificateStatus;
  if (!r.signatureValid) r.problems << QStringLiteral("signature: %1").arg(r.signatureStatus);
  if (!r.coversWholeDocument)
    r.problems << QStringLiteral("the signature does not cover the whole document");
  if (checkCertificate && !r.certificateTrusted)
    r.problems << QStringLiteral("certificate: %1").arg(r.certificateStatus);
  return r;
}

}  // namespace rb::report
