#include "report/protocol_content.h"
#include "program/imo_profile.h"
#include "report/protocol_imo.h"
#include "report/protocol_opinion.h"
#include "report/protocol_records.h"

#include <QRegularExpression>

#include "version/version.h"

namespace rb::report {
namespace {

QString orNot(const QString& value, const ProtocolTexts& t) {
  return value.isEmpty() ? t.notStated : value;
}

QString number(const std::optional<double>& v, const char* unit, const ProtocolTexts& t) {
  return v ? QStringLiteral("%1 %2").arg(*v).arg(QString::fromUtf8(unit)) : t.notStated;
}

Section labSection(const session::SessionMetadata& m, const ProtocolTexts& t) {
  return {t.secLab + "  (7.8.2.1 b, c)",
          {fields({{t.name, orNot(m.lab.name, t)},
                   {t.address, orNot(m.lab.address, t)},
                   {t.contact, orNot(m.lab.contact, t)},
                   {t.location, m.testSite.isEmpty() ? orNot(m.lab.address, t) : m.testSite}})}};
}

Section customerSection(const session::SessionMetadata& m, const ProtocolTexts& t) {
  return {t.secCustomer + "  (7.8.2.1 e)",
          {fields({{t.name, orNot(m.customer.name, t)},
                   {t.address, orNot(m.customer.address, t)},
                   {t.contact, orNot(m.customer.contact, t)}})}};
}

Section itemSection(const session::SessionMetadata& m, const ProtocolTexts& t) {
  const auto& d = m.device;
  return {t.secItem + "  (7.8.2.1 g)",
          {fields({{t.deviceType, orNot(d.type, t)},
                   {t.model, orNot(d.model, t)},
                   {t.manufacturer, orNot(d.manufacturer, t)},
                   {t.serial, orNot(d.serial, t)},
                   {t.firmware, orNot(d.firmware, t)},
                   {t.description, orNot(d.description, t)},
                   {t.condition, orNot(d.condition, t)}})}};
}

QString testedDates(const session::SessionReader& s) {
  QStringList days;
  for (const auto& run : s.runs()) {
    const QString day = run.startedUtc.left(10);
    if (!day.isEmpty() && !days.contains(day)) days << day;
  }
  return days.join(", ");
}

Section datesSection(const session::SessionReader& s, const ProtocolOptions& o,
                     const ProtocolTexts& t) {
  const auto m = s.metadata();
  return {t.secDates + "  (7.8.2.1 h, i, j, k)",
          {fields({{t.received, orNot(m.device.receivedDate, t)},
                   {t.tested, orNot(testedDates(s), t)},
                   {t.issued, o.issued.toUTC().toString(Qt::ISODate).left(10)},
                   {t.sampling, t.samplingText}})}};
}

QString analysisParameters(const session::SessionReader& s) {
  const auto run = s.lastRun(session::RunKind::Dynamic);
  const auto a = run ? s.latestAnalysis(run->id, QStringLiteral("dynamic")) : std::nullopt;
  if (!a) return {};
  const QJsonObject p = a->parameters["analysis"].toObject();
  return QStringLiteral("window %1, M = %2 s, confidence %3, RollBench %4 (git %5)")
      .arg(a->result["window"].toString())
      .arg(a->result["max_lag_s"].toDouble(), 0, 'g', 4)
      .arg(p["confidence"].toDouble())
      .arg(a->softwareVersion, a->gitHash);
}

QString leverArmText(const session::SessionMetadata& m, const ProtocolTexts& t) {
  auto metres = [&t](const std::optional<double>& v) {
    return v ? t.leverArmMetres.arg(*v) : t.notGiven;
  };
  return t.leverArmValue.arg(metres(m.standLeverArm_m), metres(m.shipLeverArm_m));
}

Section methodSection(const session::SessionReader& s, const ProtocolTexts& t) {
  const auto m = s.metadata();
  const auto& st = m.stand;
  const auto& e = m.environment;
  return {
      t.secMethod + "  (7.8.2.1 f; 7.8.3.1 a)",
      {paragraph(t.methodText),
       fields(
           {{t.software, QStringLiteral("RollBench %1 (git %2)").arg(rb::kVersion, rb::kGitHash)},
            {t.parameters, orNot(analysisParameters(s), t)},
            {t.stand, orNot(QStringList{st.model, st.serial}.join(' ').trimmed(), t)},
            {t.calibration,
             orNot(QStringList{st.calibrationCertificate, st.calibrationDate,
                               st.calibrationDue.isEmpty() ? QString() : "due " + st.calibrationDue,
                               st.calibratedBy}
                       .join(' ')
                       .simplified(),
                   t)},
            // 0 is what the metadata holds when it was never entered: not a perfect encoder.
            {t.encoderUncertainty, st.encoderUncertainty_deg > 0
                                       ? QStringLiteral("%1\u00b0").arg(st.encoderUncertainty_deg)
                                       : t.notStated},
            {t.environment,
             QStringList{number(e.temperature_c, "\u00b0C", t), number(e.humidity_pct, "%", t),
                         number(e.pressure_hpa, "hPa", t), e.notes}
                 .join("; ")},
            {t.leverArm, leverArmText(m, t)},
            {t.profile, orNot(m.profile, t)},
            {t.operatorName, orNot(m.operatorName, t)}})}};
}

QString externalStatement(const session::SessionReader& s, const ProtocolTexts& t) {
  for (const auto& e : s.audit())
    if (e.action == QLatin1String("session.import")) return t.externalImported.arg(e.detail);
  return t.external;
}

Section authorisationSection(const session::SessionMetadata& m, const ProtocolOptions& o,
                             const ProtocolTexts& t) {
  Section sec{t.secAuthorisation + "  (7.8.2.1 o)", {}};
  const QString who = o.authorisedBy.isEmpty() ? m.operatorName : o.authorisedBy;
  sec.blocks.push_back(fields(
      {{t.authorisedBy,
        orNot(QStringList{who, o.authoriserTitle}.join(", ").remove(QRegularExpression(", $")),
              t)}}));
  if (!o.signingCertificate) {
    sec.blocks.push_back(paragraph(t.notSigned));
    return sec;
  }
  sec.blocks.push_back(paragraph(t.signedWith.arg(o.signingCertificate->subject)));
  if (o.signingCertificate->selfSigned) sec.blocks.push_back(emphasis(t.testCertificate));
  return sec;
}

}  // namespace

Block paragraph(const QString& text) {
  return {Block::Kind::Paragraph, text, {}, {}, {}};
}
Block emphasis(const QString& text) {
  return {Block::Kind::Emphasis, text, {}, {}, {}};
}
Block fields(std::vector<std::pair<QString, QString>> rows) {
  return {Block::Kind::Fields, {}, std::move(rows), {}, {}};
}

ProtocolContent buildContent(const session::SessionReader& s, const ProtocolOptions& o,
                             const ProtocolTexts& t) {
  const auto m = s.metadata();
  ProtocolContent c;
  c.protocolId = o.protocolId;
  c.title = t.title;
  c.labName = m.lab.name;
  Section head{QString(), {}};
  if (!o.replaces.isEmpty())
    head.blocks.push_back(emphasis(t.amendment.arg(o.replaces, o.amendmentReason)));
  c.sections = {head,
                labSection(m, t),
                customerSection(m, t),
                itemSection(m, t),
                datesSection(s, o, t),
                methodSection(s, t)};
  QString conformityText;
  c.sections.push_back(buildResults(s, t, c.deviations, c.conformity, conformityText));
  c.sections.back().blocks.push_back(paragraph(t.relateOnly + "  (7.8.2.1 l)"));
  c.sections.back().blocks.push_back(paragraph(externalStatement(s, t) + "  (7.8.2.1 p)"));
  for (auto& imo : imoSections(s, t, c.deviations)) c.sections.push_back(std::move(imo));
  Section deviations{t.secDeviations + "  (7.8.2.1 n)", {}};
  for (const auto& d : c.deviations)
    deviations.blocks.push_back(paragraph(QString::fromUtf8("\u2022 ") + d));
  if (c.deviations.isEmpty()) deviations.blocks.push_back(paragraph(t.none));
  c.sections.push_back(deviations);
  const bool imo = m.profile == QLatin1String(program::kImoProfileName);
  const QString rule = imo ? t.imoVerdictRule.arg(t.ruleGuarded) : t.decisionRule;
  c.sections.push_back(
      {t.secConformity + "  (7.8.3.1 b; 7.8.6)", {paragraph(rule), emphasis(conformityText)}});
  if (auto opinion = opinionSection(s, t)) c.sections.push_back(std::move(*opinion));
  c.sections.push_back(authorisationSection(m, o, t));
  c.records = technicalRecords(s, o.protocolId);
  c.sections.push_back(recordsSection(c.records, s, o.language));
  return c;
}

}  // namespace rb::report
