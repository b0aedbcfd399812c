// issueProtocol: render, sign, write, record in the session; the PDF appears only when all of it
// succeeded.
#include <QCoreApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QSaveFile>

#include "dsp/error.h"
#include "report/evidence.h"
#include "report/pending_file.h"
#include "report/protocol.h"
#include "session/session_writer.h"

namespace rb::report {
namespace {

void writeFile(const QString& path, const QByteArray& bytes) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
    throw rb::Error(path.toStdString() + ": cannot write (" + file.errorString().toStdString() +
                    ")");
}

CertificateSummary prepareCertificate(const CertificateStore& store, const IssueOptions& o,
                                      const QString& lab) {
  if (!store.exists()) {
    if (!o.createTestCertificate)
      throw rb::Error("issueProtocol(): no certificate database at " +
                      store.directory().toStdString());
    store.create();
  }
  store.activate();
  if (o.nickname.isEmpty() && store.signingCertificates().empty() && o.createTestCertificate)
    return store.createTestCertificate(lab);
  return store.find(o.nickname);
}

// A protocol names the data it was computed from: never data changed since the session was closed.
void refuseChangedEvidence(const session::SessionReader& reader) {
  const QString stored = reader.contentDigest();
  if (!stored.isEmpty() &&
      reader.recomputeContentDigest(reader.contentDigestAnalysesThrough()) != stored)
    throw rb::Error(
        reader.path().toStdString() +
        ": refusing to issue a protocol: the data differs from the data "
        "recorded when the session was closed (rollbench-cli session verify says where)");
}

}  // namespace

IssuedProtocol issueProtocol(const QString& sessionPath, const QString& outputPdf,
                             const IssueOptions& o) {
  if (session::LiveLock::isHeld(sessionPath))
    throw rb::Error(
        session::LiveLock::liveMessage(sessionPath, session::LiveLock::Operation::IssueProtocol)
            .toStdString());
  ProtocolOptions protocol = o.protocol;
  CertificateStore store(o.nssDirectory);
  store.setPassword(o.password);
  ProtocolDocument document;
  {
    const session::SessionReader reader(sessionPath);
    refuseChangedEvidence(reader);
    if (o.sign)
      protocol.signingCertificate = prepareCertificate(store, o, reader.metadata().lab.name);
    if (!protocol.issued.isValid()) protocol.issued = QDateTime::currentDateTimeUtc();
    document = renderProtocol(reader, protocol);
  }
  IssuedProtocol issued{document.protocolId, outputPdf,          document.pages, o.sign, false, {},
                        document.deviations, document.conformity};
  // outputPdf appears only when everything below has succeeded (PendingFile).
  PendingFile pdf(outputPdf);
  if (o.sign) {
    const PendingFile unsignedPdf(outputPdf);
    writeFile(unsignedPdf.path(), document.pdf);
    SignOptions sign;
    sign.nickname = protocol.signingCertificate->nickname;
    sign.reason = QStringLiteral("Test protocol %1").arg(document.protocolId);
    sign.signatureText =
        QStringLiteral("%1\n%2").arg(protocol.signingCertificate->subject, document.protocolId);
    signPdf(unsignedPdf.path(), pdf.path(), store, sign);
    issued.selfSigned = protocol.signingCertificate->selfSigned;
    issued.signer = protocol.signingCertificate->subject;
  } else {
    writeFile(pdf.path(), document.pdf);
  }
  if (o.recordInSession) {
    QFile file(pdf.path());
    if (!file.open(QIODevice::ReadOnly))
      throw rb::Error(pdf.path().toStdString() + ": cannot read back (" +
                      file.errorString().toStdString() + ")");
    const QByteArray sha =
        QCryptographicHash::hash(file.readAll(), QCryptographicHash::Sha256).toHex();
    session::WriterOptions writerOptions;
    writerOptions.actor = protocol.authorisedBy;
    auto writer = session::SessionWriter::openForAppend(sessionPath, writerOptions);
    writer->recordProtocol({document.protocolId, protocol.issued.toUTC().toString(Qt::ISODate),
                            languageCode(protocol.language), protocol.authorisedBy,
                            protocol.replaces, protocol.amendmentReason, sha, issued.isSigned,
                            issued.signer, issued.selfSigned});
    writer->close();
    if (writer->failed())
      throw rb::Error(sessionPath.toStdString() + ": " + writer->failure().toStdString());
    // The same key signs the session's content digest: the raw data carries the lab's signature.
    if (o.sign) signSession(sessionPath, store, protocol.signingCertificate->nickname);
  }
  pdf.commit();
  return issued;
}

}  // namespace rb::report
