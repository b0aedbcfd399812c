#include "json/uncertainty_json.h"

#include <QJsonArray>

#include "dsp/error.h"

namespace rb::json {

QJsonObject budgetToJson(const dsp::UncertaintyBudget& b) {
  QJsonArray budget;
  for (const auto& c : b.budget) {
    QJsonObject o{{"source", QString::fromStdString(c.source)},
                  {"type", QString(QChar(c.type))},
                  {"u_deg", c.u_deg},
                  {"dof", c.dof}};
    budget.append(o);
  }
  QJsonObject j{{"budget", budget},
                {"combined_deg", b.combined_deg},
                {"effective_dof", b.effectiveDof},
                {"coverage_factor", b.coverageFactor},
                {"expanded_deg", b.expanded_deg}};
  if (!b.notes.empty()) {
    QJsonArray notes;
    for (const auto& n : b.notes) notes.append(QString::fromStdString(n));
    j["notes"] = notes;
  }
  return j;
}

std::optional<dsp::UncertaintyBudget> budgetFromJson(const QJsonObject& j) {
  if (!j.contains("expanded_deg") || !j.contains("budget")) return std::nullopt;
  dsp::UncertaintyBudget b;
  for (const auto& v : j["budget"].toArray()) {
    const QJsonObject c = v.toObject();
    const QString type = c["type"].toString("B");
    b.budget.push_back({c["source"].toString().toStdString(), type == "A" ? 'A' : 'B',
                        c["u_deg"].toDouble(), c["dof"].toDouble(dsp::kTypeBDof)});
  }
  b.combined_deg = j["combined_deg"].toDouble();
  b.effectiveDof = j["effective_dof"].toDouble();
  b.coverageFactor = j["coverage_factor"].toDouble();
  b.expanded_deg = j["expanded_deg"].toDouble();
  for (const auto& n : j["notes"].toArray()) b.notes.push_back(n.toString().toStdString());
  return b;
}

QJsonObject restNoiseToJson(const dsp::RestNoise& n) {
  QJsonArray tau, sigma;
  for (double t : n.tau_s) tau.append(t);
  for (double v : n.sigma_deg) sigma.append(v);
  return {{"tau_s", tau},
          {"sigma_deg", sigma},
          {"white", n.white},
          {"bias_instability", n.biasInstability},
          {"random_walk", n.randomWalk},
          {"record_s", n.record_s}};
}

dsp::RestNoise restNoiseFromJson(const QJsonObject& j) {
  dsp::RestNoise n;
  for (const auto& v : j["tau_s"].toArray()) n.tau_s.push_back(v.toDouble());
  for (const auto& v : j["sigma_deg"].toArray()) n.sigma_deg.push_back(v.toDouble());
  if (n.tau_s.empty() || n.tau_s.size() != n.sigma_deg.size())
    throw Error("rest_noise: tau_s and sigma_deg must be arrays of the same, non-zero length");
  n.white = j["white"].toDouble(0.0);
  n.biasInstability = j["bias_instability"].toDouble(0.0);
  n.randomWalk = j["random_walk"].toDouble(0.0);
  n.record_s = j["record_s"].toDouble(0.0);
  return n;
}

}  // namespace rb::json
