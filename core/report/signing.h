#pragma once
// Embedded PDF signatures with poppler-qt6 and an NSS certificate database (DESIGN.md §5):
// the lab's certificate (RSA; poppler 22.12 cannot sign with ECDSA P-256) is imported from
// PKCS#12 into the database; Poppler::PDFConverter::sign writes an adbe.pkcs7.detached
// signature with SHA-256; FormFieldSignature::validate verifies it.
// NSS is initialised once per process: use one database directory per process.
#include <QDateTime>
#include <QRectF>
#include <QString>
#include <QStringList>
#include <vector>

namespace rb::report {

// Where the lab's database lives unless configured: $ROLLBENCH_NSS_DIR, else
// QStandardPaths::GenericDataLocation/rollbench/nss (shared by the CLI and the GUI).
QString defaultNssDirectory();

inline constexpr const char* kTestCertificateNickname = "rollbench-test";

// A password of the NSS database or of a PKCS#12 file, held in memory only. It comes from a file
// or a pipe (fromFile: `--password-file`, /dev/fd/N), the terminal or a dialog (fromText). It
// reaches NSS tools as a file they read (-f/-k/-w FILE: mode 0600 in a private 0700 directory,
// removed at once) and poppler through its NSS password callback: never on a command line and
// never in a child process's environment.
class Password {
 public:
  Password() = default;  // empty: no password
  static Password fromText(const QString& text);
  // The file's first line (without its line end); throws rb::Error naming the file.
  static Password fromFile(const QString& path);
  bool isEmpty() const { return utf8_.isEmpty(); }
  const QByteArray& utf8() const { return utf8_; }

 private:
  QByteArray utf8_;
};

struct CertificateSummary {
  QString nickname, subject, issuer;
  QDateTime validFrom, validTo;
  bool selfSigned = false;  // no lab CA behind it: the protocol says so plainly
};

class CertificateStore {
 public:
  explicit CertificateStore(QString directory = defaultNssDirectory());
  const QString& directory() const { return directory_; }
  bool exists() const;
  // The password that unlocks the database's keys (empty: none); used by every operation.
  void setPassword(const Password& password) { password_ = password; }
  const Password& password() const { return password_; }
  // True when the database's keys are locked by a password (the GUI then asks for it).
  bool needsPassword() const;
  // True when password() unlocks them (or none is needed): the GUI asks again when it does not.
  bool unlocks() const;
  // A new database protected by password() (none when empty); throws rb::Error.
  void create() const;
  // The lab's certificate and key from a PKCS#12 file into the database (created first when
  // missing); returns its nickname. Throws rb::Error (wrong password, not PKCS#12, ...).
  QString importPkcs12(const QString& p12Path, const Password& p12Password) const;
  // A self-signed RSA-2048 test certificate made with openssl, imported and trusted here.
  CertificateSummary createTestCertificate(const QString& labName) const;
  std::vector<CertificateSummary> signingCertificates() const;
  // The certificate to sign with: by nickname, or the only/first one; throws when none.
  CertificateSummary find(const QString& nickname = {}) const;
  void activate() const;  // Poppler::setNSSDir("sql:DIR")

 private:
  QString directory_;
  Password password_;
};

// The same as a free function, for the settings page: imports `p12Path` (its password from
// `p12Password`) into the NSS database in `nssDir` (unlocked by, or created with, `dbPassword`).
QString importPkcs12(const QString& p12Path, const Password& p12Password, const QString& nssDir,
                     const Password& dbPassword);

struct SignOptions {
  QString nickname;  // empty: the store's first signing certificate
  QString reason, location;
  QString signatureText;               // shown in the visible signature box
  int page = -1;                       // 0-based; -1: the last page
  QRectF box{0.55, 0.86, 0.38, 0.08};  // normalised page coordinates
};

// Signs `input` into `output` (which may not be the same file); throws rb::Error.
void signPdf(const QString& input, const QString& output, const CertificateStore& store,
             const SignOptions& options);

struct VerificationResult {
  bool loaded = false, signaturePresent = false;
  bool signatureValid = false;       // the digest and the CMS signature hold
  bool coversWholeDocument = false;  // nothing added after signing
  bool certificateChecked = false, certificateTrusted = false;
  bool selfSigned = false;
  QString signatureStatus, certificateStatus, signer, signingTime, reason;
  QString trust;  // trustText()
  QStringList problems;
  bool ok() const;  // valid, whole document, and (if checked) trusted
};

// How far a signer's identity is established, the same words for PDFs and sessions:
// "self-signed test certificate: identity not established" for any self-signed certificate (even
// one this database marks trusted, as it does its own test certificate), "trusted by the lab's
// NSS database" only when NSS (as pdfsig) finds a chain to a certificate the lab marked trusted,
// else "not trusted by the lab's NSS database (<NSS's status>)".
QString trustText(bool selfSigned, bool trusted, const QString& status);

// Verifies every signature of the file (the report is of the last one); with checkCertificate
// the signer's certificate must be trusted by the store's database.
VerificationResult verifyPdf(const QString& path, const CertificateStore& store,
                             bool checkCertificate = true);

}  // namespace rb::report
