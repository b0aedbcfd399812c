#include "report/protocol_opinion.h"

#include <QJsonArray>

#include "session/session_reader.h"

namespace rb::report {
namespace {

QString deg(double v) {
  return QString::number(v, 'f', 4) + QStringLiteral("°");
}

QString withU(const QJsonObject& o, const char* value, const char* expanded,
              const ProtocolTexts& t) {
  return t.opinionWithU.arg(deg(o[value].toDouble()), deg(o[expanded].toDouble()));
}

std::optional<session::AnalysisRecord> latestOf(const session::SessionReader& s, const char* kind) {
  std::optional<session::AnalysisRecord> latest;
  for (auto& a : s.analyses())
    if (a.kind == QLatin1String(kind) && (!latest || a.id > latest->id)) latest = a;
  return latest;
}

// The prediction's own rows, common to a validation and a results-page prediction.
std::vector<std::pair<QString, QString>> predictionRows(const QJsonObject& p,
                                                        const ProtocolTexts& t) {
  const QJsonObject u = p["uncertainty"].toObject();
  return {{t.opinionPredicted,
           t.opinionPredictedValue.arg(deg(p["predicted_error_rms_deg"].toDouble()),
                                       deg(u["expanded_deg"].toDouble()),
                                       QString::number(u["coverage_factor"].toDouble(), 'f', 2))},
          {t.opinionSplit, t.opinionSplitValue.arg(deg(p["motion_deg"].toDouble()),
                                                   deg(p["noise_deg"].toDouble()))},
          {t.opinionRoll, t.opinionRollValue.arg(deg(p["roll_rms_deg"].toDouble()))
                              .arg(p["roll_peak_period_s"].toDouble(), 0, 'f', 1)},
          {t.opinionUncovered,
           QStringLiteral("%1 %").arg(100.0 * p["uncovered_share"].toDouble(), 0, 'f', 1)}};
}

void addNotes(Section& sec, const QJsonObject& p) {
  for (const auto& note : p["notes"].toArray())
    sec.blocks.push_back(paragraph(QString::fromUtf8("\u2022 ") + note.toString()));
}

void addValidation(Section& sec, const QJsonObject& v, const ProtocolTexts& t) {
  const QJsonObject p = v["prediction"].toObject(), en = v["e_n"].toObject();
  sec.blocks.push_back(paragraph(t.opinionBasis.arg(v["multisine"].toObject()["run"].toInt())
                                     .arg(v["replay"].toObject()["run"].toInt())));
  auto rows = predictionRows(p, t);
  rows.push_back(
      {t.opinionMultisine, withU(v["multisine"].toObject(), "error_rms_deg", "expanded_deg", t)});
  rows.push_back(
      {t.opinionReplay, withU(v["replay"].toObject(), "error_rms_deg", "expanded_deg", t)});
  rows.push_back({t.opinionEn, t.opinionEnValue.arg(en["multisine_replay"].toDouble(), 0, 'f', 2)
                                   .arg(en["prediction_replay"].toDouble(), 0, 'f', 2)
                                   .arg(en["prediction_multisine"].toDouble(), 0, 'f', 2)});
  sec.blocks.push_back(fields(std::move(rows)));
  addNotes(sec, p);
}

// The results page's prediction (session/session_prediction.h, kind "prediction").
void addPrediction(Section& sec, const QJsonObject& v, const ProtocolTexts& t) {
  const QJsonObject p = v["prediction"].toObject(), en = v["e_n"].toObject();
  const QJsonObject field = v["field_trial"].toObject(), arm = v["lever_arm"].toObject();
  sec.blocks.push_back(
      paragraph(t.opinionBasisPrediction.arg(v["stand"].toObject()["run"].toInt())));
  auto metres = [&t](const QJsonValue& x) {
    return x.isDouble() ? t.leverArmMetres.arg(x.toDouble()) : t.notGiven;
  };
  auto enText = [](const QJsonValue& x) {
    return x.isDouble() ? QString::number(x.toDouble(), 'f', 2) : QStringLiteral("—");
  };
  std::vector<std::pair<QString, QString>> rows{
      {t.opinionCondition, p["condition"].toObject()["source"].toString()},
      {t.leverArm, t.leverArmValue.arg(metres(arm["stand_m"]), metres(arm["ship_m"]))}};
  for (auto& row : predictionRows(p, t)) rows.push_back(std::move(row));
  rows.push_back(
      {t.opinionStand, withU(v["stand"].toObject(), "error_rms_deg", "expanded_deg", t)});
  rows.push_back({t.opinionFieldTrial, field.isEmpty() ? t.notGiven
                                                       : t.opinionFieldTrialValue.arg(deg(
                                                             field["error_rms_deg"].toDouble()))});
  rows.push_back({t.opinionEn, t.opinionEnPredictionValue.arg(enText(en["stand_prediction"]),
                                                              enText(en["prediction_field"]),
                                                              enText(en["stand_field"]))});
  sec.blocks.push_back(fields(std::move(rows)));
  sec.blocks.push_back(
      paragraph(arm["applied"].toBool() ? t.opinionLeverArmApplied : t.opinionLeverArmNotApplied));
  addNotes(sec, p);
}

}  // namespace

std::optional<Section> opinionSection(const session::SessionReader& s, const ProtocolTexts& t) {
  const auto validation = latestOf(s, "validation");
  const auto prediction = latestOf(s, "prediction");
  if (!validation && !prediction) return std::nullopt;
  Section sec{t.secOpinion + "  (7.8.7)", {}};
  sec.blocks.push_back(emphasis(t.opinionMarked));
  if (validation) addValidation(sec, validation->result, t);
  if (prediction) addPrediction(sec, prediction->result, t);
  sec.blocks.push_back(paragraph(t.opinionMethod));
  return sec;
}

}  // namespace rb::report
