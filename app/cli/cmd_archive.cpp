// rollbench-cli archive init|push|list|pull|trend|approve: the lab's archive on PostgreSQL
// (docs/archive.md). Passwords come only from libpq (~/.pgpass, PGPASSFILE, a service file).
#include <QJsonArray>
#include <cstdio>

#include "archive/archive_schema.h"
#include "archive/archive_store.h"
#include "cmd_archive_parts.h"
#include "commands.h"

namespace rb::cli {

const char* const kArchiveSynopsis =
    "rollbench-cli archive init --db URL [--unsealed refuse|mark] [--damaged refuse|mark]"
    " [--unsigned refuse|mark]\n"
    "       rollbench-cli archive push SESSION.rbsession --db URL [--json]\n"
    "       rollbench-cli archive list --db URL [--serial S] [--model M] [--since DATE]"
    " [--verdict pass|fail|none] [--limit N] [--json]\n"
    "       rollbench-cli archive pull ID --db URL --out SESSION.rbsession\n"
    "       rollbench-cli archive trend --db URL --model M [--json]\n"
    "       rollbench-cli archive approve ID --db URL --reason TEXT [--reject] [--json]\n"
    "URL: a libpq URI (postgresql://user@host:port/db?sslmode=verify-full) or keyword=value\n"
    "pairs (host=/run/postgresql dbname=lab). Passwords only from ~/.pgpass, PGPASSFILE or a\n"
    "service file, never from an argument.";

namespace {

using archive::ArchiveError;

void declareOptions(CommandLine& cl) {
  cl.addValue("db", "URL", "the archive: a libpq URI or keyword=value connection string");
  cl.addFlag("json", "print JSON");
  cl.addValue("serial", "S", "list: this serial number only");
  cl.addValue("model", "M", "list, trend: this model only");
  cl.addValue("since", "DATE", "list: sessions created on or after DATE (ISO 8601, UTC)");
  cl.addValue("verdict", "V", "list: pass, fail or none");
  cl.addValue("limit", "N", "list: at most N sessions, newest first");
  cl.addValue("out", "FILE", "pull: where to write the session (must not exist)");
  cl.addValue("reason", "TEXT", "approve: why (stored with who and when)");
  cl.addFlag("reject", "approve: record a rejection instead");
  for (const char* what : {"unsealed", "damaged", "unsigned"})
    cl.addValue(what, "refuse|mark",
                QStringLiteral("init: the lab's policy for %1 sessions (refuse them, or accept and "
                               "mark them)")
                    .arg(what));
}

// The policy options given, checked before anything connects.
std::optional<archive::Acceptance> acceptanceOption(const CommandLine& cl, const QString& name) {
  if (!cl.isSet(name)) return std::nullopt;
  try {
    return archive::parseAcceptance("--" + name, cl.value(name));
  } catch (const ArchiveError& e) {
    throw CliError(std::string("archive init: ") + e.what());
  }
}

int runInit(const CommandLine& cl) {
  const auto unsealed = acceptanceOption(cl, "unsealed"), damaged = acceptanceOption(cl, "damaged"),
             unsignedSessions = acceptanceOption(cl, "unsigned");
  auto c = connectArchive(cl);
  std::optional<archive::LabPolicy> policy;
  if (unsealed || damaged || unsignedSessions) {
    policy = archive::readPolicyOrDefault(*c);
    policy->unsealed = unsealed.value_or(policy->unsealed);
    policy->damaged = damaged.value_or(policy->damaged);
    policy->unsigned_ = unsignedSessions.value_or(policy->unsigned_);
  }
  const archive::InitResult r = archive::initArchive(*c, policy ? &*policy : nullptr);
  const QJsonObject policyJson{{"unsealed", archive::acceptanceName(r.policy.unsealed)},
                               {"damaged", archive::acceptanceName(r.policy.damaged)},
                               {"unsigned", archive::acceptanceName(r.policy.unsigned_)}};
  if (cl.isSet("json"))
    return printJson({{"from_version", r.fromVersion},
                      {"schema_version", r.toVersion},
                      {"policy", policyJson}}),
           kOk;
  if (r.fromVersion == r.toVersion)
    std::printf("archive %s: schema version %d, up to date\n", qPrintable(c->display()),
                r.toVersion);
  else if (r.fromVersion == 0)
    std::printf("archive %s: created, schema version %d\n", qPrintable(c->display()), r.toVersion);
  else
    std::printf("archive %s: migrated from schema version %d to %d\n", qPrintable(c->display()),
                r.fromVersion, r.toVersion);
  std::printf("policy: unsealed sessions %s, damaged %s, unsigned %s\n",
              qPrintable(policyJson["unsealed"].toString()),
              qPrintable(policyJson["damaged"].toString()),
              qPrintable(policyJson["unsigned"].toString()));
  return kOk;
}

void printPush(const QString& path, const archive::PushResult& r) {
  using Outcome = archive::PushResult::Outcome;
  if (r.outcome == Outcome::Refused) {
    std::printf("%s: REFUSED: %s\n", qPrintable(path), qPrintable(r.reason));
    return;
  }
  std::printf("%s: %s as archive id %lld (content %s, %.1f MB)%s\n", qPrintable(path),
              r.outcome == Outcome::Stored ? "stored" : "already archived",
              static_cast<long long>(r.id), qPrintable(r.contentSha256.left(16)), r.fileBytes / 1e6,
              r.marks.isEmpty() ? "" : qPrintable("; marked " + r.marks.join(", ")));
  if (!r.sameFile)
    std::printf(
        "  note: the archived file has another SHA-256 (same evidence, e.g. a protocol "
        "record added since)\n");
}

int runPush(const CommandLine& cl) {
  const QStringList paths = cl.positional().mid(1);
  if (paths.isEmpty())
    throw CliError(std::string("archive push: name a session\nusage: ") + kArchiveSynopsis);
  auto c = connectArchive(cl);
  bool allArchived = true;
  QJsonArray results;
  for (const QString& path : paths) {
    const archive::PushResult r = archive::pushSession(*c, path);
    allArchived = allArchived && r.outcome != archive::PushResult::Outcome::Refused;
    if (cl.isSet("json"))
      results.append(archive::pushResultToJson(r));
    else
      printPush(path, r);
  }
  if (cl.isSet("json"))
    printJson(results.size() == 1 ? results.first().toObject() : QJsonObject{{"results", results}});
  return allArchived ? kOk : kFailed;
}

int runPull(const CommandLine& cl) {
  const QStringList args = cl.positional();
  if (args.size() != 2)
    throw CliError(std::string("archive pull: name one ID\nusage: ") + kArchiveSynopsis);
  const qint64 id = archiveId(args[1]);
  const QString out = cl.required("out");
  auto c = connectArchive(cl);
  const QString sha = archive::pullSession(*c, id, out);
  if (cl.isSet("json")) return printJson({{"id", id}, {"out", out}, {"sha256", sha}}), kOk;
  std::printf("%s: archive id %lld, SHA-256 %s (as pushed)\n", qPrintable(out),
              static_cast<long long>(id), qPrintable(sha));
  return kOk;
}

int runApprove(const CommandLine& cl) {
  const QStringList args = cl.positional();
  if (args.size() != 2)
    throw CliError(std::string("archive approve: name one ID\nusage: ") + kArchiveSynopsis);
  const qint64 id = archiveId(args[1]);
  const QString reason = cl.required("reason");
  auto c = connectArchive(cl);
  const archive::Approval a = archive::approveSession(*c, id, !cl.isSet("reject"), reason);
  if (cl.isSet("json"))
    return printJson({{"approval_id", a.id},
                      {"id", id},
                      {"decision", a.decision},
                      {"reason", a.reason},
                      {"approved_by", a.approvedBy},
                      {"approved_utc", a.approvedUtc}}),
           kOk;
  std::printf("archive id %lld: %s by %s at %s: %s\n", static_cast<long long>(id),
              qPrintable(a.decision), qPrintable(a.approvedBy), qPrintable(a.approvedUtc),
              qPrintable(a.reason));
  return kOk;
}

}  // namespace

std::unique_ptr<archive::ArchiveConnection> connectArchive(const CommandLine& cl) {
  const QString url = cl.required("db");
  try {
    archive::parseConnectionUrl(url);
  } catch (const ArchiveError& e) {
    throw CliError(std::string("archive: ") + e.what());
  }
  return std::make_unique<archive::ArchiveConnection>(url);
}

qint64 archiveId(const QString& text) {
  bool ok = false;
  const qint64 id = text.toLongLong(&ok);
  if (!ok || id <= 0)
    throw CliError("archive: '" + text.toStdString() + "' is no archive id (see archive list)");
  return id;
}

int runArchive(const QStringList& args) {
  CommandLine cl("archive", kArchiveSynopsis);
  declareOptions(cl);
  if (!cl.parse(args)) return kOk;
  const QString action = cl.positional().value(0);
  try {
    if (action == "init") return runInit(cl);
    if (action == "push") return runPush(cl);
    if (action == "list") return runArchiveList(cl);
    if (action == "pull") return runPull(cl);
    if (action == "trend") return runArchiveTrend(cl);
    if (action == "approve") return runApprove(cl);
  } catch (const ArchiveError& e) {
    std::fprintf(stderr, "rollbench-cli archive %s: %s\n", qPrintable(action), e.what());
    return kFailed;
  }
  throw CliError("archive: unknown action '" + action.toStdString() +
                 "'\nusage: " + kArchiveSynopsis);
}

}  // namespace rb::cli
