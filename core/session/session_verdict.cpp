#include "session/session_verdict.h"

#include <QJsonArray>

#include "json/uncertainty_json.h"

namespace rb::session {
namespace {

Verdict noStatement(const QString& reason) {
  Verdict v;
  v.conformity = QStringLiteral("no statement");
  v.reasons << reason;
  return v;
}

std::optional<AnalysisRecord> latestOfKind(const SessionReader& s, const QString& kind) {
  std::optional<AnalysisRecord> best;
  for (auto& a : s.analyses())
    if (a.kind == kind &&
        (!best || a.runId > best->runId || (a.runId == best->runId && a.revision > best->revision)))
      best = a;
  return best;
}

}  // namespace

Verdict decideVerdict(const VerdictInputs& in) {
  if (!in.integrityOk)
    return noStatement(QStringLiteral("the session file failed its integrity check"));
  if (!in.sigma_deg) return noStatement(QStringLiteral("no dynamic-error result is recorded"));
  Verdict v;
  v.rule = in.rule;
  if (in.uncertainty) {
    v.expanded_deg = in.uncertainty->expanded_deg;
    v.coverageFactor = in.uncertainty->coverageFactor;
  } else if (in.ciHigh_deg) {  // a result from before the budget: the interval's upper half
    v.expanded_deg = *in.ciHigh_deg - *in.sigma_deg;
  }
  if (in.linearityPass && !*in.linearityPass) {
    v.decision = dsp::Decision::Fail;
    v.conformity = QStringLiteral("does not conform");
    v.reasons << QStringLiteral("the linearity stage failed: the channel is not linear");
    return v;
  }
  if (!in.runCompleted) {
    v.conformity = QStringLiteral("no statement");
    v.reasons << QStringLiteral("the dynamic run did not complete");
    return v;
  }
  if (!in.tolerance_deg) {
    v.conformity = QStringLiteral("no statement");
    v.reasons << QStringLiteral("no tolerance is specified for the item");
    return v;
  }
  const double t = *in.tolerance_deg, s = *in.sigma_deg, u = v.expanded_deg;
  v.decision = dsp::decide(s, u, t, in.rule);
  const QString rule = in.rule == dsp::DecisionRule::Guarded
                           ? QStringLiteral("guarded acceptance, w = U")
                           : QStringLiteral("simple acceptance, w = 0");
  const auto f = [](double x) { return QString::number(x, 'f', 4); };
  switch (v.decision) {
    case dsp::Decision::Pass:
      v.conformity = QStringLiteral("conforms");
      v.reasons << QStringLiteral("sigma %1 deg within T = %2 deg (U = %3 deg, %4)")
                       .arg(f(s), f(t), f(u), rule);
      break;
    case dsp::Decision::Fail:
      v.conformity = QStringLiteral("does not conform");
      v.reasons << QStringLiteral("sigma %1 deg exceeds T = %2 deg (U = %3 deg, %4)")
                       .arg(f(s), f(t), f(u), rule);
      break;
    case dsp::Decision::NoStatement:
      v.conformity = QStringLiteral("inconclusive");
      v.reasons << QStringLiteral("T = %2 deg lies within sigma %1 deg +- U = %3 deg (%4)")
                       .arg(f(s), f(t), f(u), rule);
      break;
  }
  if (!in.linearityPass) v.reasons << QStringLiteral("no linearity stage is recorded");
  return v;
}

VerdictInputs verdictInputs(const SessionReader& s, dsp::DecisionRule rule) {
  VerdictInputs in;
  in.rule = rule;
  in.integrityOk = s.openReport().ok();
  in.tolerance_deg = s.metadata().device.tolerance_deg;
  if (const auto lin = latestOfKind(s, QStringLiteral("linearity")))
    in.linearityPass = lin->result["pass"].toBool();
  const auto run = s.lastRun(RunKind::Dynamic);
  const auto a = run ? s.latestAnalysis(run->id, QStringLiteral("dynamic")) : std::nullopt;
  if (!a) return in;
  in.runCompleted = run->status == RunStatus::Completed;
  in.sigma_deg = a->result["error_rms_deg"].toDouble();
  in.uncertainty = json::budgetFromJson(a->result["uncertainty"].toObject());
  const auto ci = a->result["error_rms_ci95_deg"].toArray();
  if (ci.size() == 2) in.ciHigh_deg = ci[1].toDouble();
  return in;
}

Verdict sessionVerdict(const SessionReader& s, dsp::DecisionRule rule) {
  return decideVerdict(verdictInputs(s, rule));
}

}  // namespace rb::session
