#pragma once
// The test protocol: a PDF made from a session, with the content of ISO/IEC 17025:2017
// 7.8.2.1 a-p (docs/protocol.md), in English or Russian, optionally signed.
//
//   rb::report::IssueOptions o;
//   o.protocol.language = rb::report::Language::Russian;
//   o.protocol.authorisedBy = "I. Ivanov";
//   o.sign = true;                                  // lab certificate from the NSS database
//   auto issued = rb::report::issueProtocol("test.rbsession", "protocol.pdf", o);
//   auto check = rb::report::verifyPdf("protocol.pdf",
//   rb::report::CertificateStore(o.nssDirectory));
#include <QByteArray>
#include <QDateTime>
#include <QString>
#include <QStringList>
#include <optional>

#include "report/signing.h"
#include "session/session_reader.h"

namespace rb::report {

enum class Language { English, Russian };
std::optional<Language> parseLanguage(const QString& code);  // "en", "ru"
QString languageCode(Language language);

struct ProtocolOptions {
  Language language = Language::English;
  QString protocolId;  // empty: "<session id prefix>-P<n>" (n = protocols issued so far + 1)
  QString authorisedBy, authoriserTitle;  // empty: the lab's operator as recorded
  QString replaces, amendmentReason;      // an amended protocol: the id it replaces and why
  QDateTime issued;                       // invalid: now
  std::optional<CertificateSummary> signingCertificate;  // stated on the protocol when signed
};

struct ProtocolDocument {
  QString protocolId;
  QByteArray pdf;
  int pages = 0;
  QStringList deviations;
  QString conformity;  // "conforms", "does not conform", "inconclusive", "no statement"
};

// Draws the protocol (QtGui: needs a QGuiApplication, e.g. on the offscreen platform).
ProtocolDocument renderProtocol(const session::SessionReader& session,
                                const ProtocolOptions& options);
QString nextProtocolId(const session::SessionReader& session);

struct IssueOptions {
  ProtocolOptions protocol;
  bool sign = false;
  QString nssDirectory = defaultNssDirectory();
  QString nickname;                   // the lab certificate; empty: the first one
  Password password;                  // of the NSS database (the GUI asks; the CLI reads a file)
  bool createTestCertificate = true;  // when the database has none (first run): self-signed
  bool recordInSession = true;        // the protocol (and signature) into the session's records
};

struct IssuedProtocol {
  QString protocolId, path;
  int pages = 0;
  bool isSigned = false, selfSigned = false;
  QString signer;
  QStringList deviations;
  QString conformity;
};

// Renders, signs if asked, writes `outputPdf`, and records it in the session; throws rb::Error.
IssuedProtocol issueProtocol(const QString& sessionPath, const QString& outputPdf,
                             const IssueOptions& options);

}  // namespace rb::report
