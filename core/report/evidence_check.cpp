// A protocol against a session: the records it states (XMP) and the session's digest now.
#include <poppler-qt6.h>
#include <QCoreApplication>
#include <QXmlStreamReader>
#include <memory>

#include "report/evidence.h"

namespace rb::report {

std::optional<ProtocolRecords> readProtocolRecords(const QString& pdfPath) {
  std::unique_ptr<Poppler::Document> doc(Poppler::Document::load(pdfPath));
  if (!doc || doc->isLocked()) return std::nullopt;
  QXmlStreamReader xml(doc->metadata());
  ProtocolRecords r;
  bool any = false;
  while (!xml.atEnd()) {
    if (xml.readNext() != QXmlStreamReader::StartElement ||
        xml.namespaceUri() != QLatin1String(kRecordsNamespace))
      continue;
    const QString name = xml.name().toString(), text = xml.readElementText().trimmed();
    any = true;
    if (name == "protocolId")
      r.protocolId = text;
    else if (name == "sessionId")
      r.sessionId = text;
    else if (name == "sessionFile")
      r.sessionFile = text;
    else if (name == "contentSha256")
      r.contentSha256 = text;
    else if (name == "analysesThrough")
      r.analysesThrough = text.toLongLong();
  }
  if (!any || r.contentSha256.isEmpty()) return std::nullopt;
  return r;
}

QString dataDiffersText() {
  return QCoreApplication::translate(
      "rb::report", "the session's data differs from the data this protocol was computed from");
}

SessionMatch matchSession(const ProtocolRecords& stated, const session::SessionReader& session) {
  SessionMatch m;
  const QString id = session.metadata().sessionId;
  m.sameSession = id == stated.sessionId;
  m.recomputedSha256 = session.recomputeContentDigest(stated.analysesThrough);
  m.sameData = m.sameSession && m.recomputedSha256 == stated.contentSha256;
  if (!m.sameSession)
    m.reason = QCoreApplication::translate(
                   "rb::report",
                   "the session's data differs from the data this protocol was computed from: it "
                   "is another session (%1; the protocol names %2)")
                   .arg(id, stated.sessionId);
  else if (!m.sameData)
    m.reason = QCoreApplication::translate(
                   "rb::report",
                   "the session's data differs from the data this protocol was computed from "
                   "(content digest %1, the protocol states %2)")
                   .arg(m.recomputedSha256, stated.contentSha256);
  return m;
}

}  // namespace rb::report
