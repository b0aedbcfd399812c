#include "json/noise_json.h"

#include <QJsonArray>
#include <cmath>

namespace rb::json {
namespace {

QJsonValue number(double v) {
  return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

QJsonValue term(const std::optional<double>& v, const QString& unit, const QString& meaning) {
  if (!v) return QJsonValue();
  return QJsonObject{{"value", *v}, {"unit", unit}, {"meaning", meaning}};
}

QJsonObject noiseJson(const noise::NoiseModel& m, const QString& unit) {
  QJsonObject bias;
  if (m.biasInstability)
    bias = {{"value", *m.biasInstability},
            {"unit", unit},
            {"tau_s", m.biasInstabilityTau_s},
            {"meaning", "flicker floor: sigma_min = 0.664 B"}};
  return {{"model",
           "IEEE Std 952-1997 annex C / IEEE Std 1554-2005: "
           "sigma^2 = N^2/tau + (2 ln2/pi) B^2 + K^2 tau/3"},
          {"white_noise", term(m.white, unit + "*s^0.5",
                               "white angle noise (angle random walk for rate data): N")},
          {"bias_instability", m.biasInstability ? QJsonValue(bias) : QJsonValue()},
          {"random_walk", term(m.randomWalk, unit + "/s^0.5",
                               "random walk of the angle (rate random walk for rate data): K")},
          {"minimum_deviation",
           QJsonObject{{"sigma", m.minimumSigma}, {"tau_s", m.biasInstabilityTau_s}}},
          {"points_fitted", static_cast<qint64>(m.pointsFitted)}};
}

}  // namespace

QJsonObject stabilityToJson(const noise::StabilityResult& r, const noise::StabilityOptions& o,
                            const StabilityInput& in) {
  QJsonArray tau, sigma, n, alpha, edf, id, lower, upper;
  for (const auto& p : r.points) {
    tau.append(p.tau_s);
    sigma.append(p.sigma);
    n.append(static_cast<qint64>(p.n));
    alpha.append(p.alpha);
    edf.append(number(p.edf));
    id.append(noise::noiseIdMethodName(p.noiseId));
    lower.append(number(p.lower));
    upper.append(number(p.upper));
  }
  return {{"input", QJsonObject{{"file", QString::fromStdString(in.file)},
                                {"column", QString::fromStdString(in.column)},
                                {"samples", static_cast<qint64>(r.samples)}}},
          {"deviation", noise::deviationName(o.deviation)},
          {"data", o.data == noise::DataKind::Phase ? "phase" : "frequency"},
          {"rate_hz", in.rate_hz},
          {"unit", in.unit},
          {"tau_s", tau},
          {"sigma", sigma},
          {"n", n},
          {"alpha", alpha},
          {"edf", edf},
          {"noise_id", id},
          {"ci68", QJsonObject{{"confidence", o.confidence}, {"lower", lower}, {"upper", upper}}},
          {"noise", noiseJson(r.model, in.unit)}};
}

std::optional<dsp::RestNoise> restNoiseFromStability(const QJsonObject& j) {
  const QString deviation = j["deviation"].toString();
  if ((deviation != "oadev" && deviation != "adev") || j["data"].toString() != "frequency" ||
      j["unit"].toString() != "deg")
    return std::nullopt;
  dsp::RestNoise n;
  const QJsonArray tau = j["tau_s"].toArray(), sigma = j["sigma"].toArray();
  for (qsizetype k = 0; k < std::min(tau.size(), sigma.size()); ++k) {
    if (!(sigma[k].toDouble() > 0)) continue;  // a flat record (quantised to one step)
    n.tau_s.push_back(tau[k].toDouble());
    n.sigma_deg.push_back(sigma[k].toDouble());
  }
  if (n.tau_s.empty()) return std::nullopt;
  const QJsonObject model = j["noise"].toObject();
  n.white = model["white_noise"].toObject()["value"].toDouble(0.0);
  n.biasInstability = model["bias_instability"].toObject()["value"].toDouble(0.0);
  n.randomWalk = model["random_walk"].toObject()["value"].toDouble(0.0);
  const double rate = j["rate_hz"].toDouble(0.0);
  n.record_s = rate > 0 ? j["input"].toObject()["samples"].toDouble(0.0) / rate : 0.0;
  return n;
}

}  // namespace rb::json
