#pragma once
// What binds a protocol and a session to the evidence (docs/protocol.md "Technical records",
// docs/session-format.md "Content digest"):
//  - a protocol states, visibly (section "Technical records", ISO/IEC 17025 7.5) and in its XMP
//    metadata, the session id, the file name, the content digest and the analysis it runs
//    through; matchSession() recomputes the session's digest through that analysis;
//  - a session can carry a detached CMS signature of its content digest (NSS, the lab's key, the
//    same trust as the PDF), stored as a "session.sign" audit entry; verifySessionSignature()
//    checks it against the digest recomputed now.
#include <QString>
#include <optional>
#include <vector>

#include "report/signing.h"
#include "session/session_reader.h"

namespace rb::report {

// The XMP namespace of the records in a protocol PDF (rb:protocolId, rb:sessionId, rb:sessionFile,
// rb:contentSha256, rb:analysesThrough).
inline constexpr const char* kRecordsNamespace = "http://ns.rollbench.org/protocol/1/";

struct ProtocolRecords {
  QString protocolId, sessionId, sessionFile, contentSha256;
  qint64 analysesThrough = 0;
};

// The records a protocol PDF states in its XMP metadata; nullopt when it states none (a protocol
// of an older RollBench) or the file is no readable PDF.
std::optional<ProtocolRecords> readProtocolRecords(const QString& pdfPath);

struct SessionMatch {
  bool sameSession = false;  // the session ids agree
  bool sameData = false;     // and the digest recomputed through the stated analysis equals it
  QString recomputedSha256;
  QString reason;  // empty when both hold
  bool ok() const { return sameSession && sameData; }
};

// The reason every failed match gives first (the CLI and the session browser print it).
QString dataDiffersText();
SessionMatch matchSession(const ProtocolRecords& stated, const session::SessionReader& session);

struct SessionSignature {
  qint64 auditId = 0;
  QString timeUtc, signer, contentSha256;
  qint64 analysesThrough = 0;
  bool digestMatches = false;       // the signed digest equals the one recomputed now
  bool signatureValid = false;      // the CMS signature of the digest holds (NSS)
  bool certificateTrusted = false;  // NSS: the signer chains to a certificate the lab trusts
  bool selfSigned = false;
  QString status;  // NSS's verdict ("GoodSignature", "DigestMismatch", ...)
  QStringList problems;
  bool ok() const { return digestMatches && signatureValid && certificateTrusted; }
};

// Signs the session's content digest (through its newest analysis) with the store's certificate
// and appends the signature to the session (reopened and resealed); returns it. Throws rb::Error.
SessionSignature signSession(const QString& sessionPath, const CertificateStore& store,
                             const QString& nickname = {});
// Every signature the session carries, oldest first, each checked against the file now.
std::vector<SessionSignature> verifySessionSignatures(const session::SessionReader& session,
                                                      const CertificateStore& store);

}  // namespace rb::report
