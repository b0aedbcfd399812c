// The results' subsection "Sensor noise at rest" (issue 15): the rest run's overlapping Allan
// deviation on log-log axes, the IEEE Std 952 noise terms with their units, the record's length,
// the share it has in sigma's budget, and the references.
#include <QJsonArray>
#include <cmath>

#include "report/protocol_content.h"
#include "report/protocol_texts.h"

namespace rb::report {
namespace {

QString figure(double v) {
  return QString::number(v, 'g', 4);
}

std::vector<double> numbers(const QJsonArray& a) {
  std::vector<double> out;
  for (const auto& v : a) out.push_back(v.toDouble());
  return out;
}

// A fitted term's value with its unit, or "not supported by the data".
QString term(const QJsonValue& v, const QString& unit, const ProtocolTexts& t) {
  if (!v.isObject()) return t.restNotFitted;
  return figure(v.toObject()["value"].toDouble()) + ' ' + unit;
}

}  // namespace

void addRestNoise(const session::SessionReader& s, const ProtocolTexts& t, Section& sec,
                  const QJsonObject* dynamicResult) {
  const auto run = s.lastRun(session::RunKind::Rest);
  const auto a = run ? s.latestAnalysis(run->id, QStringLiteral("noise")) : std::nullopt;
  if (!a) return;
  const QJsonObject r = a->result;
  const QJsonObject model = r["noise"].toObject();
  const double rate = r["rate_hz"].toDouble();
  const qint64 samples = r["input"].toObject()["samples"].toInteger();
  sec.blocks.push_back(emphasis(t.restHeading));
  std::vector<std::pair<QString, QString>> f{
      {t.record, t.restRecordValue.arg(samples)
                     .arg(rate, 0, 'g', 6)
                     .arg(rate > 0 ? samples / rate : 0.0, 0, 'f', 1)},
      {t.restWhite, term(model["white_noise"], QStringLiteral("°·s^½"), t)},
      {t.restBias, model["bias_instability"].isObject()
                       ? t.restBiasValue.arg(term(model["bias_instability"], "°", t))
                             .arg(figure(model["bias_instability"].toObject()["tau_s"].toDouble()))
                       : t.restNotFitted},
      {t.restWalk, term(model["random_walk"], QStringLiteral("°/s^½"), t)},
      {t.restMinimum,
       t.restMinimumValue.arg(figure(model["minimum_deviation"].toObject()["sigma"].toDouble()))
           .arg(figure(model["minimum_deviation"].toObject()["tau_s"].toDouble()))}};
  if (dynamicResult)
    for (const auto& v : (*dynamicResult)["uncertainty"].toObject()["budget"].toArray())
      if (v.toObject()["source"].toString() == QLatin1String("sensor drift (at rest)"))
        f.push_back(
            {t.restBudget, t.restBudgetValue.arg(figure(v.toObject()["u_deg"].toDouble()))
                               .arg((*dynamicResult)["duration_s"].toDouble() / 2.0, 0, 'f', 1)});
  sec.blocks.push_back(fields(std::move(f)));
  PlotSpec p{t.restPlotTitle,
             t.restTau,
             t.restSigma,
             true,
             {{t.restSeries, numbers(r["tau_s"].toArray()), numbers(r["sigma"].toArray()), false}},
             std::nullopt,
             true};
  sec.blocks.push_back({Block::Kind::Plot, {}, {}, {}, p});
  sec.blocks.push_back(paragraph(t.restMethod));
}

}  // namespace rb::report
