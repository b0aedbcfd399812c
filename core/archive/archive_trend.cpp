// modelTrend(): sigma and U of a model over time, with Shewhart-style limits mean +- 3 sd of the
// accepted results (sample standard deviation, n - 1).
#include <QJsonArray>
#include <cmath>

#include "archive/archive_schema.h"
#include "archive/archive_store.h"

namespace rb::archive {
namespace {

QJsonValue json(std::optional<double> v) {
  return v ? QJsonValue(*v) : QJsonValue();
}
QJsonValue json(double v) {
  return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

QJsonObject limitsJson(const ControlLimits& l) {
  return {{"accepted", l.accepted},
          {"mean", json(l.mean)},
          {"sd", json(l.sd)},
          {"lower", json(l.lower)},
          {"upper", json(l.upper)}};
}

bool outside(std::optional<double> v, const ControlLimits& l) {
  return v && std::isfinite(l.lower) && (*v < l.lower || *v > l.upper);
}

}  // namespace

ControlLimits controlLimits(const std::vector<double>& values) {
  ControlLimits l;
  l.accepted = static_cast<int>(values.size());
  if (values.size() < 2) return l;
  double sum = 0.0;
  for (double v : values) sum += v;
  l.mean = sum / values.size();
  double ss = 0.0;
  for (double v : values) ss += (v - l.mean) * (v - l.mean);
  l.sd = std::sqrt(ss / (values.size() - 1));
  l.lower = l.mean - 3.0 * l.sd;
  l.upper = l.mean + 3.0 * l.sd;
  return l;
}

Trend modelTrend(ArchiveConnection& c, const QString& model) {
  checkSchema(c);
  if (model.isEmpty()) throw ArchiveError("trend: name the model (--model M)");
  // The latest archived result of each session (a re-analysis is archived as a new row).
  QSqlQuery q =
      c.run("trend",
            "SELECT id, session_id, serial, to_char(t AT TIME ZONE 'UTC', "
            "'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"'),"
            " verdict, error_rms_deg, u_deg, accepted FROM ("
            " SELECT DISTINCT ON (s.session_id) s.id, s.session_id, s.serial,"
            "  coalesce(s.tested_utc, s.created_utc) AS t, s.verdict, s.error_rms_deg, s.u_deg,"
            "  coalesce((SELECT a.decision = 'approved' FROM rollbench.approvals a"
            "   WHERE a.session_pk = s.id ORDER BY a.id DESC LIMIT 1), false) AS accepted"
            " FROM rollbench.sessions s WHERE s.model = ? AND s.error_rms_deg IS NOT NULL"
            " ORDER BY s.session_id, s.id DESC) latest ORDER BY t, id",
            {model});
  Trend t;
  t.model = model;
  std::vector<double> sigmas, us;
  while (q.next()) {
    TrendPoint p;
    p.id = q.value(0).toLongLong();
    p.sessionId = q.value(1).toString(), p.serial = q.value(2).toString();
    p.testedUtc = q.value(3).toString(), p.verdict = q.value(4).toString();
    p.errorRms_deg = q.value(5).toDouble();
    if (!q.value(6).isNull()) p.u_deg = q.value(6).toDouble();
    p.accepted = q.value(7).toBool();
    if (p.accepted) {
      sigmas.push_back(*p.errorRms_deg);
      if (p.u_deg) us.push_back(*p.u_deg);
    }
    t.points.push_back(p);
  }
  t.sigma = controlLimits(sigmas);
  t.u = controlLimits(us);
  for (auto& p : t.points)
    p.outsideLimits = outside(p.errorRms_deg, t.sigma) || outside(p.u_deg, t.u);
  return t;
}

QJsonObject trendToJson(const Trend& t) {
  QJsonArray points;
  for (const auto& p : t.points)
    points.append(QJsonObject{{"id", p.id},
                              {"session_id", p.sessionId},
                              {"serial", p.serial},
                              {"tested_utc", p.testedUtc},
                              {"verdict", p.verdict},
                              {"error_rms_deg", json(p.errorRms_deg)},
                              {"u_deg", json(p.u_deg)},
                              {"accepted", p.accepted},
                              {"outside_limits", p.outsideLimits}});
  return {
      {"model", t.model},
      {"points", points},
      {"limits", QJsonObject{{"error_rms_deg", limitsJson(t.sigma)}, {"u_deg", limitsJson(t.u)}}}};
}

}  // namespace rb::archive
