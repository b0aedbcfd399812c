#include "json/uncertainty_json.h"

#include <QJsonArray>

namespace rb::json {

QJsonObject budgetToJson(const dsp::UncertaintyBudget& b) {
  QJsonArray budget;
  for (const auto& c : b.budget)
    budget.append(QJsonObject{{"source", QString::fromStdString(c.source)},
                              {"type", QString(QChar(c.type))},
                              {"u_deg", c.u_deg},
                              {"dof", c.dof}});
  return {{"budget", budget},
          {"combined_deg", b.combined_deg},
          {"effective_dof", b.effectiveDof},
          {"coverage_factor", b.coverageFactor},
          {"expanded_deg", b.expanded_deg}};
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
  return b;
}

}  // namespace rb::json
