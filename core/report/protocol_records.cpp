#include "report/protocol_records.h"

#include <QCoreApplication>
#include <QFileInfo>

#include "report/protocol_texts.h"

namespace rb::report {
namespace {

QString describe(const std::optional<session::AnalysisRecord>& a, const QString& kind,
                 const ProtocolTexts& t) {
  if (!a) return {};
  return t.recDescribe.arg(kind).arg(a->runId).arg(a->revision).arg(a->id);
}

// 64 hex digits in four groups of 16, so that the line wraps between groups only.
QString grouped(const QString& hex) {
  QStringList groups;
  for (qsizetype i = 0; i < hex.size(); i += 16) groups << hex.mid(i, 16);
  return groups.join(' ');
}

QString xmlText(const QString& s) {
  return s.toHtmlEscaped();
}

}  // namespace

ProtocolRecords technicalRecords(const session::SessionReader& s, const QString& protocolId) {
  ProtocolRecords r;
  r.protocolId = protocolId;
  r.sessionId = s.metadata().sessionId;
  r.sessionFile = QFileInfo(s.path()).fileName();
  for (const auto& a : s.analyses()) r.analysesThrough = std::max(r.analysesThrough, a.id);
  r.contentSha256 = s.recomputeContentDigest(r.analysesThrough);
  return r;
}

Section recordsSection(const ProtocolRecords& r, const session::SessionReader& s,
                       Language language) {
  const ProtocolTexts& t = protocolTexts(language);
  QStringList analyses;
  for (const auto& line : {describe(s.latestAnalysisOfKind("dynamic"), t.recDynamic, t),
                           describe(s.latestAnalysisOfKind("linearity"), t.recLinearity, t)})
    if (!line.isEmpty()) analyses << line;
  return {t.recHeading + "  (ISO/IEC 17025 7.5)",
          {paragraph(t.recIntro),
           fields({{t.recSessionId, r.sessionId},
                   {t.recFile, r.sessionFile},
                   {t.recDigest, grouped(r.contentSha256)},
                   {t.recThrough, r.analysesThrough > 0
                                      ? QStringLiteral("1 \u2013 %1").arg(r.analysesThrough)
                                      : t.recNone},
                   {t.recReported, analyses.isEmpty() ? t.recNone : analyses.join('\n')}}),
           paragraph(t.recCheck)}};
}

QByteArray recordsXmp(const ProtocolRecords& r, const QString& title) {
  const QString xmp = QStringLiteral(
      "<?xpacket begin=\"\uFEFF\" id=\"W5M0MpCehiHzreSzNTczkc9d\"?>\n"
      "<x:xmpmeta xmlns:x=\"adobe:ns:meta/\">\n"
      " <rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\">\n"
      "  <rdf:Description rdf:about=\"\" xmlns:dc=\"http://purl.org/dc/elements/1.1/\"\n"
      "    xmlns:xmp=\"http://ns.adobe.com/xap/1.0/\" xmlns:rb=\"%1\">\n"
      "   <dc:title><rdf:Alt><rdf:li xml:lang=\"x-default\">%2</rdf:li></rdf:Alt></dc:title>\n"
      "   <xmp:CreatorTool>RollBench</xmp:CreatorTool>\n"
      "   <rb:protocolId>%3</rb:protocolId>\n"
      "   <rb:sessionId>%4</rb:sessionId>\n"
      "   <rb:sessionFile>%5</rb:sessionFile>\n"
      "   <rb:contentSha256>%6</rb:contentSha256>\n"
      "   <rb:analysesThrough>%7</rb:analysesThrough>\n"
      "  </rdf:Description>\n"
      " </rdf:RDF>\n"
      "</x:xmpmeta>\n"
      "<?xpacket end=\"w\"?>");
  return xmp
      .arg(QString::fromLatin1(kRecordsNamespace), xmlText(title), xmlText(r.protocolId),
           xmlText(r.sessionId), xmlText(r.sessionFile), r.contentSha256,
           QString::number(r.analysesThrough))
      .toUtf8();
}

}  // namespace rb::report
