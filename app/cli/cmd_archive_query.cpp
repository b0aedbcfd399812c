// rollbench-cli archive list|trend: what the archive holds, and a model's results over time.
#include <QJsonArray>
#include <cmath>
#include <cstdio>

#include "archive/archive_store.h"
#include "cmd_archive_parts.h"

namespace rb::cli {
namespace {

QString number(std::optional<double> v, int decimals = 4) {
  return v && std::isfinite(*v) ? QString::number(*v, 'f', decimals) : QStringLiteral("-");
}

void printLimits(const char* what, const archive::ControlLimits& l) {
  if (l.accepted < 2) {
    std::printf("%-6s control limits: need two accepted results, have %d\n", what, l.accepted);
    return;
  }
  std::printf(
      "%-6s mean %.4f deg, sd %.4f deg, limits [%.4f, %.4f] deg (mean +- 3 sd of %d accepted)\n",
      what, l.mean, l.sd, l.lower, l.upper, l.accepted);
}

}  // namespace

int runArchiveList(const CommandLine& cl) {
  archive::ListFilter f;
  f.serial = cl.value("serial"), f.model = cl.value("model"), f.since = cl.value("since");
  f.verdict = cl.value("verdict");
  if (!f.verdict.isEmpty() && f.verdict != "pass" && f.verdict != "fail" && f.verdict != "none")
    throw CliError("archive list: --verdict '" + f.verdict.toStdString() +
                   "' is not pass, fail or none");
  if (cl.isSet("limit")) {
    const auto limit = cl.number("limit");
    if (!limit || *limit < 1 || *limit != std::floor(*limit))
      throw CliError("archive list: --limit must be a whole number >= 1");
    f.limit = static_cast<int>(*limit);
  }
  auto c = connectArchive(cl);
  const auto rows = archive::listSessions(*c, f);
  if (cl.isSet("json")) {
    QJsonArray sessions;
    for (const auto& s : rows) sessions.append(archive::sessionToJson(s));
    return printJson({{"sessions", sessions}}), kOk;
  }
  std::printf("%6s  %-16s  %-14s  %-12s  %8s  %8s  %-7s  %-14s  %s\n", "id", "created (UTC)",
              "serial", "model", "sigma,deg", "U,deg", "verdict", "stand", "notes");
  for (const auto& s : rows) {
    QStringList notes = s.marks;
    if (!s.approval.isEmpty()) notes << s.approval;
    std::printf("%6lld  %-16s  %-14s  %-12s  %8s  %8s  %-7s  %-14s  %s\n",
                static_cast<long long>(s.id), qPrintable(s.createdUtc.left(16).replace('T', ' ')),
                qPrintable(s.serial), qPrintable(s.model), qPrintable(number(s.errorRms_deg)),
                qPrintable(number(s.u_deg)), qPrintable(s.verdict), qPrintable(s.stand),
                qPrintable(notes.join(", ")));
  }
  std::printf("%zu session(s)\n", rows.size());
  return kOk;
}

int runArchiveTrend(const CommandLine& cl) {
  const QString model = cl.required("model");
  auto c = connectArchive(cl);
  const archive::Trend t = archive::modelTrend(*c, model);
  if (cl.isSet("json")) return printJson(archive::trendToJson(t)), kOk;
  std::printf("model %s: %zu tested session(s)\n", qPrintable(model), t.points.size());
  printLimits("sigma", t.sigma);
  printLimits("U", t.u);
  for (const auto& p : t.points)
    std::printf("%6lld  %-16s  %-14s  sigma %s  U %s  %-7s %s%s\n", static_cast<long long>(p.id),
                qPrintable(p.testedUtc.left(16).replace('T', ' ')), qPrintable(p.serial),
                qPrintable(number(p.errorRms_deg)), qPrintable(number(p.u_deg)),
                qPrintable(p.verdict), p.accepted ? "accepted" : "",
                p.outsideLimits ? "  OUTSIDE THE LIMITS" : "");
  return kOk;
}

}  // namespace rb::cli
