// Reproduction check and comparison of sessions (session_review.h).
#include <QJsonArray>
#include <cmath>

#include "json/analysis_json.h"
#include "session/session_review.h"

namespace rb::session {
namespace {

void compareValues(const QJsonValue& a, const QJsonValue& b, const QString& key,
                   ReproductionCheck& check);

void compareObjects(const QJsonObject& a, const QJsonObject& b, const QString& prefix,
                    ReproductionCheck& check) {
  for (auto it = a.begin(); it != a.end(); ++it) {
    const QString key = prefix.isEmpty() ? it.key() : prefix + '.' + it.key();
    if (!b.contains(it.key()))
      check.mismatchedKeys << key;
    else
      compareValues(it.value(), b.value(it.key()), key, check);
  }
  for (auto it = b.begin(); it != b.end(); ++it)
    if (!a.contains(it.key()))
      check.mismatchedKeys << (prefix.isEmpty() ? it.key() : prefix + '.' + it.key());
}

void compareValues(const QJsonValue& a, const QJsonValue& b, const QString& key,
                   ReproductionCheck& check) {
  if (a.type() != b.type()) {
    check.mismatchedKeys << key;
  } else if (a.isDouble()) {
    const double x = a.toDouble(), y = b.toDouble();
    const double scale = std::max(std::abs(x), std::abs(y));
    const double deviation = x == y ? 0.0 : std::abs(x - y) / scale;
    ++check.numbersCompared;
    if (deviation > check.maxRelativeDeviation)
      check.maxRelativeDeviation = deviation, check.worstKey = key;
  } else if (a.isObject()) {
    compareObjects(a.toObject(), b.toObject(), key, check);
  } else if (a.isArray()) {
    const QJsonArray x = a.toArray(), y = b.toArray();
    if (x.size() != y.size()) check.mismatchedKeys << key + QStringLiteral("[size]");
    for (qsizetype i = 0; i < std::min(x.size(), y.size()); ++i)
      compareValues(x[i], y[i], QStringLiteral("%1[%2]").arg(key).arg(i), check);
  } else if (a != b) {
    check.mismatchedKeys << key;
  }
}

std::optional<double> number(const QJsonObject& o, const char* key) {
  return o.contains(key) ? std::optional<double>(o[key].toDouble()) : std::nullopt;
}

}  // namespace

bool ReproductionCheck::reproduces(double tolerance) const {
  return mismatchedKeys.isEmpty() && numbersCompared > 0 && maxRelativeDeviation <= tolerance;
}

ReproductionCheck checkReproduction(const SessionReader& reader, const AnalysisRecord& stored) {
  if (stored.kind != QLatin1String("dynamic"))
    throw SessionError("checkReproduction(): analysis " + std::to_string(stored.id) +
                       " is of kind '" + stored.kind.toStdString() +
                       "'; only dynamic analyses are recomputed here");
  RunStreams streams{stored.referenceStream, stored.deviceStream};
  // Exactly the stored parameters: a rest run recorded after this analysis is not read into it.
  DynamicParameters parameters = parametersFromJson(stored.parameters);
  parameters.sessionRestNoise = false;
  const auto analysis = analyzeRun(reader, stored.runId, parameters, &streams);
  ReproductionCheck check;
  compareObjects(stored.result,
                 json::analysisToJson(analysis.result, stored.result.contains("transfer")),
                 QString(), check);
  return check;
}

SessionSummary summarizeSession(const QString& path) {
  const SessionReader reader(path);
  const SessionMetadata m = reader.metadata();
  SessionSummary s{
      path, m.sessionId, m.device.type,           m.device.model, m.device.serial, {}, {}, {}, {},
      {},   0,           reader.openReport().ok()};
  const auto run = reader.lastRun(RunKind::Dynamic);
  if (!run) return s;
  s.testedUtc = run->startedUtc;
  if (const auto a = reader.latestAnalysis(run->id, QStringLiteral("dynamic"))) {
    s.errorRms_deg = number(a->result, "error_rms_deg");
    s.bias_deg = number(a->result, "bias_deg");
    const QJsonArray ci = a->result["error_rms_ci95_deg"].toArray();
    if (ci.size() == 2) s.ciLow_deg = ci[0].toDouble(), s.ciHigh_deg = ci[1].toDouble();
    s.revision = a->revision;
  }
  return s;
}

SessionComparison compareSessions(const QStringList& paths) {
  SessionComparison c;
  double sum = 0, sumSq = 0;
  for (const auto& path : paths) {
    c.sessions.push_back(summarizeSession(path));
    const auto& rms = c.sessions.back().errorRms_deg;
    if (!rms) continue;
    ++c.withResult;
    sum += *rms;
    sumSq += *rms * *rms;
    c.minRms_deg = c.withResult == 1 ? *rms : std::min(c.minRms_deg, *rms);
    c.maxRms_deg = c.withResult == 1 ? *rms : std::max(c.maxRms_deg, *rms);
  }
  if (c.withResult > 0) c.meanRms_deg = sum / c.withResult;
  if (c.withResult > 1)
    c.stdRms_deg = std::sqrt(
        std::max(0.0, (sumSq - c.withResult * c.meanRms_deg * c.meanRms_deg) / (c.withResult - 1)));
  return c;
}

QJsonObject comparisonToJson(const SessionComparison& c) {
  auto opt = [](const std::optional<double>& v) { return v ? QJsonValue(*v) : QJsonValue(); };
  auto num = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
  QJsonArray rows;
  for (const auto& s : c.sessions)
    rows.append(QJsonObject{{"path", s.path},
                            {"session_id", s.sessionId},
                            {"device_type", s.deviceType},
                            {"model", s.model},
                            {"serial", s.serial},
                            {"tested_utc", s.testedUtc},
                            {"error_rms_deg", opt(s.errorRms_deg)},
                            {"ci_low_deg", opt(s.ciLow_deg)},
                            {"ci_high_deg", opt(s.ciHigh_deg)},
                            {"bias_deg", opt(s.bias_deg)},
                            {"revision", s.revision},
                            {"integrity_ok", s.integrityOk}});
  return {{"sessions", rows},
          {"with_result", c.withResult},
          {"mean_rms_deg", num(c.meanRms_deg)},
          {"std_rms_deg", num(c.stdRms_deg)},
          {"min_rms_deg", num(c.minRms_deg)},
          {"max_rms_deg", num(c.maxRms_deg)}};
}

}  // namespace rb::session
