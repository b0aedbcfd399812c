#include "session/session_verdict.h"

#include <QJsonArray>
#include <cmath>

#include "json/uncertainty_json.h"
#include "session/imo_session.h"

namespace rb::session {
namespace {

Verdict noStatement(const QString& reason) {
  Verdict v;
  v.conformity = QStringLiteral("no statement");
  v.reasons << reason;
  return v;
}

QString ruleName(dsp::DecisionRule rule) {
  return rule == dsp::DecisionRule::Guarded ? QStringLiteral("guarded acceptance, w = U")
                                            : QStringLiteral("simple acceptance, w = 0");
}

QString criterionReason(const ProfileCriterion& c, const QString& verb) {
  const auto f = [](double x) { return QString::number(x, 'f', 3); };
  return QStringLiteral(
             "%1 %2: error %3 %4 against the limit %5 %4 (U = %6 %4) at its binding "
             "reading, %7 readings")
      .arg(c.name, verb, f(c.error), c.unit, f(c.limit), f(c.expanded))
      .arg(c.readings);
}

// The profile's criteria decide first; sigma beside them where a tolerance is set.
Verdict decideProfile(const VerdictInputs& in, const ProfileInputs& p) {
  if (!p.error.isEmpty())
    return noStatement(
        QStringLiteral("the %1 criteria could not be evaluated: %2").arg(p.name, p.error));
  if (p.criteria.empty())
    return noStatement(QStringLiteral("the %1 criteria have no readings").arg(p.name));
  Verdict v;
  v.rule = in.rule;
  v.decision = dsp::Decision::Pass;
  for (const auto& c : p.criteria) {
    if (c.decision == dsp::Decision::Fail) {
      v.decision = dsp::Decision::Fail;
      v.reasons << criterionReason(c, QStringLiteral("fails"));
    } else if (c.decision == dsp::Decision::NoStatement || c.readings == 0) {
      if (v.decision == dsp::Decision::Pass) v.decision = dsp::Decision::NoStatement;
      v.reasons << criterionReason(c, QStringLiteral("allows no statement"));
    }
  }
  if (v.decision == dsp::Decision::Pass)
    v.reasons << QStringLiteral("every %1 criterion passes (%2)").arg(p.name, ruleName(in.rule));
  if (in.sigma_deg && in.tolerance_deg && in.runCompleted) {
    VerdictInputs sigmaOnly = in;
    sigmaOnly.profile.reset();
    sigmaOnly.linearityPass = true;  // not part of the profile
    const Verdict s = decideVerdict(sigmaOnly);
    v.expanded_deg = s.expanded_deg, v.coverageFactor = s.coverageFactor;
    if (s.decision == dsp::Decision::Fail ||
        (s.decision == dsp::Decision::NoStatement && v.decision == dsp::Decision::Pass))
      v.decision = s.decision;
    v.reasons << s.reasons;
  }
  v.conformity = v.decision == dsp::Decision::Pass   ? QStringLiteral("conforms")
                 : v.decision == dsp::Decision::Fail ? QStringLiteral("does not conform")
                                                     : QStringLiteral("inconclusive");
  return v;
}

ProfileInputs imoInputs(const SessionReader& s) {
  ProfileInputs p;
  p.name = QString::fromLatin1(program::kImoProfileName);
  try {
    const auto r = evaluateImoSession(s);
    for (const auto& c : r.evaluation.criteria) {
      ProfileCriterion out;
      out.name = QString::fromStdString(c.name), out.unit = QString::fromStdString(c.unit);
      out.decision = c.decision;
      out.readings = static_cast<int>(c.readings.size());
      if (!c.readings.empty()) {
        const auto& b = c.readings[c.binding];
        out.error = std::fabs(b.error), out.limit = b.limit, out.expanded = b.expanded;
      }
      p.criteria.push_back(out);
    }
  } catch (const std::exception& e) {
    p.error = QString::fromUtf8(e.what());
  }
  return p;
}

}  // namespace

Verdict decideVerdict(const VerdictInputs& in) {
  if (!in.integrityOk)
    return noStatement(QStringLiteral("the session file failed its integrity check"));
  if (in.profile) return decideProfile(in, *in.profile);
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
  const QString rule = ruleName(in.rule);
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
  if (const auto lin = s.latestAnalysisOfKind(QStringLiteral("linearity")))
    in.linearityPass = lin->result["pass"].toBool();
  if (in.integrityOk && s.metadata().profile == program::kImoProfileName) in.profile = imoInputs(s);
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
