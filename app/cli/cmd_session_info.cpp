// rollbench-cli session info: what a session holds, as text or JSON.
#include <QJsonArray>
#include <cstdio>

#include "cmd_session_parts.h"
#include "session/session_verdict.h"

namespace rb::cli {
namespace {

QJsonValue finite(double v) {
  return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

// The counts of what can be read: on a damaged file the table's totals may be unreadable or
// count chunks that fail their CRC.
void countReadable(const session::SessionReader& reader, session::StreamInfo& s) {
  session::ChunkReadStats stats;
  const auto series = reader.readStream(s.id, {}, &stats);
  s.chunks = stats.chunksRead;
  s.samples = static_cast<qint64>(series.size());
  s.first_s = series.size() ? series.time_s.front() : NAN;
  s.last_s = series.size() ? series.time_s.back() : NAN;
}

// Reads one part of the session; on a damaged file a part that cannot be read is named in
// `unreadable` instead of ending the listing.
template <typename Read>
void readPart(const char* part, QJsonArray& unreadable, Read&& read) {
  try {
    read();
  } catch (const rb::Error& e) {
    unreadable.append(
        QStringLiteral("%1: %2").arg(QLatin1String(part), QString::fromUtf8(e.what())));
  }
}

QJsonValue optionalNumber(const std::optional<double>& v) {
  return v ? QJsonValue(*v) : QJsonValue();
}

QString leverArmText(const QJsonValue& v) {
  return v.isDouble() ? QString("%1 m").arg(v.toDouble()) : QString("not given");
}

// "N 0.002 deg*s^0.5, B -, K 1e-05 deg/s^0.5": the fitted terms, "-" where the data gave none.
QString noiseFigure(const QJsonObject& model) {
  auto term = [&](const char* key, const char* name) {
    const QJsonObject t = model[key].toObject();
    return t.isEmpty() ? QString("%1 -").arg(name)
                       : QString("%1 %2 %3")
                             .arg(name)
                             .arg(t["value"].toDouble(), 0, 'g', 4)
                             .arg(t["unit"].toString());
  };
  return term("white_noise", "N") + ", " + term("bias_instability", "B") + ", " +
         term("random_walk", "K");
}

}  // namespace

QJsonObject sessionInfoJson(const session::SessionReader& reader,
                            const session::IntegrityReport& report) {
  const auto m = reader.metadata();
  QJsonArray streams, runs, analyses, protocols, unreadable;
  readPart("streams", unreadable, [&] {
    for (auto s : reader.streams()) {
      if (!report.ok()) countReadable(reader, s);
      streams.append(QJsonObject{{"id", s.id},
                                 {"name", s.spec.name},
                                 {"role", session::roleName(s.spec.role)},
                                 {"unit", s.spec.unit},
                                 {"source", s.spec.source},
                                 {"chunks", s.chunks},
                                 {"samples", s.samples},
                                 {"first_s", finite(s.first_s)},
                                 {"last_s", finite(s.last_s)}});
    }
  });
  readPart("runs", unreadable, [&] {
    for (const auto& r : reader.runs())
      runs.append(QJsonObject{{"id", r.id},
                              {"kind", session::kindName(r.kind)},
                              {"name", r.name},
                              {"status", session::statusName(r.status)},
                              {"detail", r.statusDetail},
                              {"start_s", r.start_s},
                              {"end_s", finite(r.end_s)},
                              {"started_utc", r.startedUtc}});
  });
  readPart("analyses", unreadable, [&] {
    for (const auto& a : reader.analyses())
      analyses.append(QJsonObject{{"id", a.id},
                                  {"run", a.runId},
                                  {"kind", a.kind},
                                  {"revision", a.revision},
                                  {"reason", a.reason},
                                  {"actor", a.actor},
                                  {"created_utc", a.createdUtc},
                                  {"error_rms_deg", a.result.value("error_rms_deg")},
                                  {"gain_mean", a.result.value("gain_mean")},
                                  {"pass", a.result.value("pass")},
                                  {"uncertainty", a.result.value("uncertainty")},
                                  {"dynamic_bias_deg", a.result.value("dynamic_bias_deg")},
                                  {"total_error_deg", a.result.value("total_error_deg")},
                                  {"noise", a.result.value("noise")}});
  });
  QJsonObject verdict;
  readPart("verdict", unreadable, [&] {
    auto inputs = session::verdictInputs(reader);
    inputs.integrityOk = report.ok();
    const auto v = session::decideVerdict(inputs);
    verdict = {{"decision", v.code()},
               {"conformity", v.conformity},
               {"reasons", QJsonArray::fromStringList(v.reasons)},
               {"decision_rule", QString::fromStdString(dsp::decisionRuleName(v.rule))},
               {"expanded_deg", v.expanded_deg},
               {"coverage_factor", v.coverageFactor}};
  });
  readPart("protocols", unreadable, [&] {
    for (const auto& p : reader.protocols())
      protocols.append(QJsonObject{{"id", p.protocolId},
                                   {"issued_utc", p.issuedUtc},
                                   {"signed", p.isSigned},
                                   {"replaces", p.replaces},
                                   {"self_signed", p.selfSignedCertificate}});
  });
  return {{"path", reader.path()},
          {"schema_version", reader.schemaVersion()},
          {"session_id", m.sessionId},
          {"created_utc", m.createdUtc},
          {"software_version", m.softwareVersion},
          {"git_hash", m.gitHash},
          {"closed_cleanly", reader.closedCleanly()},
          {"live", report.live},
          {"damaged", !report.ok()},
          {"content_sha256", reader.contentDigest()},
          {"content_analyses_through", reader.contentDigestAnalysesThrough()},
          {"device", QJsonObject{{"type", m.device.type},
                                 {"model", m.device.model},
                                 {"serial", m.device.serial},
                                 {"firmware", m.device.firmware}}},
          {"operator", m.operatorName},
          {"lever_arm", QJsonObject{{"stand_m", optionalNumber(m.standLeverArm_m)},
                                    {"ship_m", optionalNumber(m.shipLeverArm_m)}}},
          {"customer", m.customer.name},
          {"lab", m.lab.name},
          {"streams", streams},
          {"runs", runs},
          {"analyses", analyses},
          {"protocols", protocols},
          {"verdict", verdict},
          {"unreadable", unreadable}};
}

void printSessionInfo(const QJsonObject& o) {
  const QJsonObject d = o["device"].toObject();
  const char* state = o["live"].toBool()             ? "recording in progress"
                      : o["damaged"].toBool()        ? "DAMAGED"
                      : o["closed_cleanly"].toBool() ? "closed"
                                                     : "NOT closed cleanly";
  std::printf("Session    %s (schema %d, %s)\n", qPrintable(o["session_id"].toString()),
              o["schema_version"].toInt(), state);
  std::printf("Software   RollBench %s (git %s), created %s\n",
              qPrintable(o["software_version"].toString()), qPrintable(o["git_hash"].toString()),
              qPrintable(o["created_utc"].toString()));
  std::printf("Content    SHA-256 %s (through analysis %lld)\n",
              o["content_sha256"].toString().isEmpty() ? "none recorded (never closed)"
                                                       : qPrintable(o["content_sha256"].toString()),
              static_cast<long long>(o["content_analyses_through"].toInteger()));
  std::printf("Device     %s %s, serial %s\n", qPrintable(d["type"].toString()),
              qPrintable(d["model"].toString()), qPrintable(d["serial"].toString()));
  const QJsonObject arm = o["lever_arm"].toObject();
  std::printf("Lever arm  on the stand %s, on the ship %s (height above the roll axis)\n",
              qPrintable(leverArmText(arm["stand_m"])), qPrintable(leverArmText(arm["ship_m"])));
  for (const auto& v : o["streams"].toArray()) {
    const QJsonObject s = v.toObject();
    std::printf("Stream     %-10s %-9s %lld samples in %lld chunks (%s)\n",
                qPrintable(s["name"].toString()), qPrintable(s["role"].toString()),
                static_cast<long long>(s["samples"].toInteger()),
                static_cast<long long>(s["chunks"].toInteger()),
                qPrintable(s["source"].toString()));
  }
  for (const auto& v : o["runs"].toArray()) {
    const QJsonObject r = v.toObject();
    std::printf("Run %-6lld %-9s %-12s %s %s\n", static_cast<long long>(r["id"].toInteger()),
                qPrintable(r["kind"].toString()), qPrintable(r["status"].toString()),
                qPrintable(r["name"].toString()), qPrintable(r["detail"].toString()));
  }
  for (const auto& v : o["analyses"].toArray()) {
    const QJsonObject a = v.toObject();
    // A dynamic analysis is summed up by sigma, a linearity table by its mean gain, the noise at
    // rest by its IEEE 952 terms.
    const QString figure =
        a["kind"].toString() == "noise"       ? noiseFigure(a["noise"].toObject())
        : a["kind"].toString() == "linearity" ? QString("K mean %1, %2")
                                                    .arg(a["gain_mean"].toDouble(), 0, 'f', 4)
                                                    .arg(a["pass"].toBool() ? "pass" : "fail")
        : a["error_rms_deg"].isDouble()
            ? QString("sigma %1 deg, U %2 deg (k %3)")
                  .arg(a["error_rms_deg"].toDouble(), 0, 'f', 4)
                  .arg(a["uncertainty"].toObject()["expanded_deg"].toDouble(), 0, 'f', 4)
                  .arg(a["uncertainty"].toObject()["coverage_factor"].toDouble(), 0, 'f', 2)
            : QString("sigma unreadable");
    std::printf("Analysis %lld run %lld %s rev %d: %s (%s)\n",
                static_cast<long long>(a["id"].toInteger()),
                static_cast<long long>(a["run"].toInteger()), qPrintable(a["kind"].toString()),
                a["revision"].toInt(), qPrintable(figure), qPrintable(a["reason"].toString()));
  }
  for (const auto& v : o["protocols"].toArray())
    std::printf("Protocol   %s issued %s%s\n", qPrintable(v.toObject()["id"].toString()),
                qPrintable(v.toObject()["issued_utc"].toString()),
                v.toObject()["signed"].toBool() ? ", signed" : "");
  const QJsonObject verdict = o["verdict"].toObject();
  if (!verdict.isEmpty())
    std::printf("Verdict    %s (%s; %s acceptance): %s\n",
                qPrintable(verdict["decision"].toString().toUpper()),
                qPrintable(verdict["conformity"].toString()),
                qPrintable(verdict["decision_rule"].toString()),
                qPrintable(verdict["reasons"].toVariant().toStringList().join("; ")));
  for (const auto& v : o["unreadable"].toArray())
    std::printf("Unreadable %s\n", qPrintable(v.toString()));
}

}  // namespace rb::cli
