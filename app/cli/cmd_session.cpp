// rollbench-cli session info|verify|export|reanalyze|import|compare: QA review of .rbsession files.
#include <QJsonArray>
#include <cstdio>

#include "cmd_session_parts.h"
#include "command_line.h"
#include "commands.h"
#include "json/analysis_json.h"
#include "session/session_review.h"

namespace rb::cli {
namespace {

const char* kSynopsis =
    "rollbench-cli session info|verify|export|reanalyze|sign SESSION.rbsession [--json] [...]\n"
    "       rollbench-cli session import --reference REF.csv --device DEV.csv --out "
    "SESSION.rbsession\n"
    "       rollbench-cli session compare A.rbsession B.rbsession ... [--json]";

QJsonObject issuesJson(const session::IntegrityReport& r) {
  QJsonArray issues;
  for (const auto& i : r.issues)
    issues.append(QJsonObject{
        {"severity", i.severity == session::IntegrityIssue::Severity::Error     ? "error"
                     : i.severity == session::IntegrityIssue::Severity::Warning ? "warning"
                                                                                : "info"},
        {"where", i.where},
        {"what", i.what}});
  return {{"ok", r.ok()},
          {"sealed", r.sealed},
          {"seal_matches", r.sealMatches},
          {"sqlite_ok", r.sqliteOk},
          {"audit_chain_ok", r.auditChainOk},
          {"chunks_total", r.chunksTotal},
          {"chunks_valid", r.chunksValid},
          {"issues", issues}};
}

// The issues and the chunk/seal/audit summary, as `session verify` and `session info` print them.
void printIntegrity(const session::IntegrityReport& report) {
  for (const auto& i : report.issues)
    std::printf("%-8s %s: %s\n",
                i.severity == session::IntegrityIssue::Severity::Error ? "ERROR" : "warning",
                qPrintable(i.where), qPrintable(i.what));
  std::printf("chunks   %lld of %lld valid; seal %s; audit chain %s\n",
              static_cast<long long>(report.chunksValid),
              static_cast<long long>(report.chunksTotal),
              report.sealed ? (report.sealMatches ? "ok" : "BROKEN") : "absent",
              report.auditChainOk ? "ok" : "BROKEN");
}

// info runs the full check too: a damaged file is reported as verify reports it, and fails.
int runInfo(const CommandLine& cl, const QString& path) {
  const session::SessionReader reader(path);
  const session::IntegrityReport report = reader.verify();
  QJsonObject info = sessionInfoJson(reader, report);
  info["integrity"] = issuesJson(report);
  if (cl.isSet("json")) return printJson(info), report.ok() ? kOk : kFailed;
  printSessionInfo(info);
  if (!report.ok() || !report.issues.empty()) printIntegrity(report);
  if (!report.ok()) std::printf("SESSION IS DAMAGED (details: rollbench-cli session verify)\n");
  return report.ok() ? kOk : kFailed;
}

int runSessionVerify(const CommandLine& cl, const QString& path) {
  const session::SessionReader reader(path);
  const session::IntegrityReport report = reader.verify();
  QJsonArray reproduced;
  bool allReproduce = true;
  for (const auto& a : reader.analyses()) {
    if (a.kind != QLatin1String("dynamic") || !report.ok()) continue;
    const auto check = session::checkReproduction(reader, a);
    allReproduce = allReproduce && check.reproduces();
    reproduced.append(QJsonObject{{"analysis", a.id},
                                  {"revision", a.revision},
                                  {"reproduces", check.reproduces()},
                                  {"max_relative_deviation", check.maxRelativeDeviation},
                                  {"worst_key", check.worstKey}});
  }
  QJsonObject o = issuesJson(report);
  o["live"] = report.live;
  o["reproduction"] = reproduced;
  bool ok = report.ok() && allReproduce;
  o["signatures"] = verifySignatures(cl, reader, ok);
  o["ok"] = ok;
  if (cl.isSet("json")) {
    printJson(o);
  } else {
    printIntegrity(report);
    for (const auto& r : reproduced) {
      const QJsonObject x = r.toObject();
      std::printf("analysis %lld rev %d: recomputed, max relative deviation %.3g%s\n",
                  static_cast<long long>(x["analysis"].toInteger()), x["revision"].toInt(),
                  x["max_relative_deviation"].toDouble(),
                  x["reproduces"].toBool() ? "" : "  NOT REPRODUCED");
    }
    printSignatures(o["signatures"].toArray(), cl.isSet("require-signature"));
    std::printf("%s\n", !ok           ? "SESSION FAILS VERIFICATION"
                        : report.live ? "recording in progress: what is committed so far verifies"
                                      : "session verifies");
  }
  return ok ? kOk : kFailed;
}

int runCompare(const CommandLine& cl, const QStringList& paths) {
  if (paths.isEmpty())
    throw CliError("session compare: name at least one session\nusage: " + std::string(kSynopsis));
  const auto c = session::compareSessions(paths);
  if (cl.isSet("json")) return printJson(session::comparisonToJson(c)), kOk;
  for (const auto& s : c.sessions)
    std::printf("%-16s %-12s sigma %s deg  (rev %d)  %s\n", qPrintable(s.serial),
                qPrintable(s.model),
                s.errorRms_deg ? qPrintable(QString::number(*s.errorRms_deg, 'f', 4)) : "-",
                s.revision, qPrintable(s.path));
  std::printf("sigma across %d sessions: mean %.4f deg, std %.4f deg, range %.4f-%.4f deg\n",
              c.withResult, c.meanRms_deg, c.stdRms_deg, c.minRms_deg, c.maxRms_deg);
  return kOk;
}

}  // namespace

int runSession(const QStringList& args) {
  CommandLine cl("session", kSynopsis);
  declareSessionOptions(cl);
  declareSignOptions(cl);
  if (!cl.parse(args)) return kOk;
  const QStringList words = cl.positional();
  const QString action = words.value(0);
  if (action == "import") return runImport(cl);
  if (action == "compare") return runCompare(cl, words.mid(1));
  if (words.size() != 2)
    throw CliError("session: expected an action and one SESSION.rbsession\nusage: " +
                   std::string(kSynopsis));
  if (action == "info") return runInfo(cl, words[1]);
  if (action == "verify") return runSessionVerify(cl, words[1]);
  if (action == "export") return runExport(cl, words[1]);
  if (action == "reanalyze") return runReanalyze(cl, words[1]);
  if (action == "sign") return runSign(cl, words[1]);
  throw CliError("session: unknown action '" + action.toStdString() +
                 "'\nusage: " + std::string(kSynopsis));
}

}  // namespace rb::cli
