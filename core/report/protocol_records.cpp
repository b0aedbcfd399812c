#include "report/protocol_records.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace rb::report {
namespace {

struct RecordsTexts {
  QString heading, intro, sessionId, file, digest, through, reported, dynamic, linearity, none,
      check;
};

RecordsTexts recordsTexts(Language language) {
  if (language == Language::Russian)
    return {
        QString::fromUtf8("10. Технические записи"),
        QString::fromUtf8(
            "Результаты вычислены из данных сеанса, указанного ниже. Дайджест SHA-256 "
            "охватывает все отсчёты, прогоны и их программы, метаданные и анализы до "
            "указанного включительно (docs/session-format.md)."),
        QString::fromUtf8("Идентификатор сеанса"),
        QString::fromUtf8("Файл сеанса"),
        QString::fromUtf8("Дайджест содержимого (SHA-256)"),
        QString::fromUtf8("Охватывает анализы"),
        QString::fromUtf8("Представленные анализы"),
        QString::fromUtf8("динамический"),
        QString::fromUtf8("линейность"),
        QString::fromUtf8("нет"),
        QString::fromUtf8("Проверка: rollbench-cli verify ПРОТОКОЛ.pdf --session ФАЙЛ.rbsession")};
  return {QStringLiteral("10. Technical records"),
          QStringLiteral(
              "The results were computed from the session below. The SHA-256 content digest "
              "covers every sample, the runs and their programs, the metadata and the analyses "
              "up to the one named (docs/session-format.md)."),
          QStringLiteral("Session id"),
          QStringLiteral("Session file"),
          QStringLiteral("Content digest (SHA-256)"),
          QStringLiteral("Covers analyses"),
          QStringLiteral("Analyses reported"),
          QStringLiteral("dynamic"),
          QStringLiteral("linearity"),
          QStringLiteral("none"),
          QStringLiteral("Check: rollbench-cli verify PROTOCOL.pdf --session FILE.rbsession")};
}

// The analyses the results section reports: the newest revision of the last run of each kind.
std::optional<session::AnalysisRecord> reported(const session::SessionReader& s,
                                                const QString& kind) {
  std::optional<session::AnalysisRecord> best;
  for (auto& a : s.analyses())
    if (a.kind == kind &&
        (!best || std::pair(a.runId, a.revision) > std::pair(best->runId, best->revision)))
      best = a;
  return best;
}

QString describe(const std::optional<session::AnalysisRecord>& a, const QString& kind) {
  if (!a) return {};
  return QStringLiteral("%1: run %2, revision %3 (analysis %4)")
      .arg(kind)
      .arg(a->runId)
      .arg(a->revision)
      .arg(a->id);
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
  const RecordsTexts t = recordsTexts(language);
  QStringList analyses;
  for (const auto& line : {describe(reported(s, "dynamic"), t.dynamic),
                           describe(reported(s, "linearity"), t.linearity)})
    if (!line.isEmpty()) analyses << line;
  return {t.heading + "  (ISO/IEC 17025 7.5)",
          {paragraph(t.intro),
           fields({{t.sessionId, r.sessionId},
                   {t.file, r.sessionFile},
                   {t.digest, grouped(r.contentSha256)},
                   {t.through, r.analysesThrough > 0
                                   ? QStringLiteral("1 \u2013 %1").arg(r.analysesThrough)
                                   : t.none},
                   {t.reported, analyses.isEmpty() ? t.none : analyses.join('\n')}}),
           paragraph(t.check)}};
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
