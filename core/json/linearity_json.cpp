#include "json/linearity_json.h"

#include <QJsonArray>

#include "json/json_fields.h"

namespace rb::json {

QJsonObject linearityPointToJson(const program::LinearityPoint& p) {
  return {{"period_s", p.period_s},
          {"amplitude_deg", p.amplitude_deg},
          {"gain", p.gain},
          {"phase_deg", p.phase_deg},
          {"residual_deg", p.residual_deg},
          {"thd", p.thd},
          {"pass", p.pass},
          {"amplitude_reference_deg", p.amplitudeReference_deg},
          {"amplitude_device_deg", p.amplitudeDevice_deg},
          {"u_gain", p.uGain},
          {"u_phase_deg", p.uPhase_deg},
          {"u_dof", p.uDof},
          {"decision", QString::fromStdString(dsp::decisionName(p.decision))}};
}

QJsonObject linearityTableToJson(const program::LinearityTable& t) {
  QJsonArray points;
  for (const auto& p : t.points) points.append(linearityPointToJson(p));
  return {{"tolerance", t.tolerance},
          {"points", points},
          {"gain_mean", t.gainMean},
          {"gain_std", t.gainStd},
          {"pass", t.pass},
          {"decision", QString::fromStdString(dsp::decisionName(t.decision))}};
}

program::LinearityTable linearityTableFromJson(const QJsonObject& json, const std::string& source) {
  const Fields in(json, source);
  program::LinearityTable t;
  t.tolerance = in.positive("tolerance");
  const QJsonArray points = in.array("points");
  for (qsizetype i = 0; i < points.size(); ++i) {
    const Fields p = in.item(points, i, "points");
    program::LinearityPoint point;
    point.period_s = p.positive("period_s");
    point.amplitude_deg = p.nonNegative("amplitude_deg");
    point.gain = p.nonNegative("gain");
    point.phase_deg = p.number("phase_deg");
    point.residual_deg = p.nonNegative("residual_deg");
    point.thd = p.nonNegative("thd");
    point.pass = p.boolean("pass");
    if (p.has("amplitude_reference_deg"))
      point.amplitudeReference_deg = p.nonNegative("amplitude_reference_deg");
    if (p.has("amplitude_device_deg"))
      point.amplitudeDevice_deg = p.nonNegative("amplitude_device_deg");
    if (p.has("u_gain")) point.uGain = p.nonNegative("u_gain");
    if (p.has("u_phase_deg")) point.uPhase_deg = p.nonNegative("u_phase_deg");
    if (p.has("u_dof")) point.uDof = p.nonNegative("u_dof");
    t.points.push_back(point);
  }
  t.gainMean = in.number("gain_mean");
  t.gainStd = in.nonNegative("gain_std");
  t.pass = in.boolean("pass");
  program::decideLinearity(t);  // from the stored numbers; old tables, without u, get them too
  return t;
}

QJsonObject linearityResultToJson(const program::LinearityPoint& p, double tolerance) {
  QJsonObject o = linearityPointToJson(p);
  o["tolerance"] = tolerance;
  return o;
}

}  // namespace rb::json
