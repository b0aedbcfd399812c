#include "session/metadata_store.h"

#include <QJsonDocument>
#include <functional>
#include <utility>
#include <vector>

#include "session/schema.h"

namespace rb::session {
namespace {

using TextField = std::function<QString&(SessionMetadata&)>;
using NumberField = std::function<std::optional<double>&(SessionMetadata&)>;

const std::vector<std::pair<QString, TextField>>& textFields() {
  static const std::vector<std::pair<QString, TextField>> fields{
      {"device.type", [](SessionMetadata& m) -> QString& { return m.device.type; }},
      {"device.model", [](SessionMetadata& m) -> QString& { return m.device.model; }},
      {"device.serial", [](SessionMetadata& m) -> QString& { return m.device.serial; }},
      {"device.firmware", [](SessionMetadata& m) -> QString& { return m.device.firmware; }},
      {"device.manufacturer", [](SessionMetadata& m) -> QString& { return m.device.manufacturer; }},
      {"device.description", [](SessionMetadata& m) -> QString& { return m.device.description; }},
      {"device.condition", [](SessionMetadata& m) -> QString& { return m.device.condition; }},
      {"device.received_date",
       [](SessionMetadata& m) -> QString& { return m.device.receivedDate; }},
      {"operator", [](SessionMetadata& m) -> QString& { return m.operatorName; }},
      {"customer.name", [](SessionMetadata& m) -> QString& { return m.customer.name; }},
      {"customer.address", [](SessionMetadata& m) -> QString& { return m.customer.address; }},
      {"customer.contact", [](SessionMetadata& m) -> QString& { return m.customer.contact; }},
      {"lab.name", [](SessionMetadata& m) -> QString& { return m.lab.name; }},
      {"lab.address", [](SessionMetadata& m) -> QString& { return m.lab.address; }},
      {"lab.contact", [](SessionMetadata& m) -> QString& { return m.lab.contact; }},
      {"test_site", [](SessionMetadata& m) -> QString& { return m.testSite; }},
      {"stand.model", [](SessionMetadata& m) -> QString& { return m.stand.model; }},
      {"stand.serial", [](SessionMetadata& m) -> QString& { return m.stand.serial; }},
      {"stand.calibration_certificate",
       [](SessionMetadata& m) -> QString& { return m.stand.calibrationCertificate; }},
      {"stand.calibration_date",
       [](SessionMetadata& m) -> QString& { return m.stand.calibrationDate; }},
      {"stand.calibration_due",
       [](SessionMetadata& m) -> QString& { return m.stand.calibrationDue; }},
      {"stand.calibrated_by", [](SessionMetadata& m) -> QString& { return m.stand.calibratedBy; }},
      {"environment.notes", [](SessionMetadata& m) -> QString& { return m.environment.notes; }},
      {"profile", [](SessionMetadata& m) -> QString& { return m.profile; }},
      {schema::kSessionIdKey, [](SessionMetadata& m) -> QString& { return m.sessionId; }},
      {schema::kCreatedKey, [](SessionMetadata& m) -> QString& { return m.createdUtc; }},
      {schema::kSoftwareKey, [](SessionMetadata& m) -> QString& { return m.softwareVersion; }},
      {schema::kGitHashKey, [](SessionMetadata& m) -> QString& { return m.gitHash; }},
  };
  return fields;
}

const std::vector<std::pair<QString, NumberField>>& numberFields() {
  static const std::vector<std::pair<QString, NumberField>> fields{
      {"device.tolerance_deg",
       [](SessionMetadata& m) -> std::optional<double>& { return m.device.tolerance_deg; }},
      {"device.linearity_tolerance",
       [](SessionMetadata& m) -> std::optional<double>& { return m.device.linearityTolerance; }},
      {"environment.temperature_c",
       [](SessionMetadata& m) -> std::optional<double>& { return m.environment.temperature_c; }},
      {"environment.humidity_pct",
       [](SessionMetadata& m) -> std::optional<double>& { return m.environment.humidity_pct; }},
      {"environment.pressure_hpa",
       [](SessionMetadata& m) -> std::optional<double>& { return m.environment.pressure_hpa; }},
      {"stand.lever_arm_m",
       [](SessionMetadata& m) -> std::optional<double>& { return m.standLeverArm_m; }},
      {"ship.lever_arm_m",
       [](SessionMetadata& m) -> std::optional<double>& { return m.shipLeverArm_m; }},
  };
  return fields;
}

QString number(double v) {
  return QString::number(v, 'g', 17);
}

}  // namespace

QMap<QString, QString> metadataToKeys(const SessionMetadata& metadata) {
  SessionMetadata m = metadata;
  QMap<QString, QString> keys;
  for (const auto& [key, field] : textFields())
    if (!field(m).isEmpty()) keys[key] = field(m);
  for (const auto& [key, field] : numberFields())
    if (field(m)) keys[key] = number(*field(m));
  if (m.device.workingBand) {
    keys["device.band_low_hz"] = number(m.device.workingBand->low_hz);
    keys["device.band_high_hz"] = number(m.device.workingBand->high_hz);
  }
  keys["stand.encoder_uncertainty_deg"] = number(m.stand.encoderUncertainty_deg);
  if (!m.profileJson.isEmpty())
    keys["profile.json"] =
        QString::fromUtf8(QJsonDocument(m.profileJson).toJson(QJsonDocument::Compact));
  for (auto it = m.extra.cbegin(); it != m.extra.cend(); ++it) keys["x." + it.key()] = it.value();
  return keys;
}

SessionMetadata metadataFromKeys(const QMap<QString, QString>& keys) {
  SessionMetadata m;
  for (const auto& [key, field] : textFields()) field(m) = keys.value(key);
  for (const auto& [key, field] : numberFields())
    if (keys.contains(key)) field(m) = keys.value(key).toDouble();
  if (keys.contains("device.band_low_hz") && keys.contains("device.band_high_hz"))
    m.device.workingBand = dsp::Band{keys.value("device.band_low_hz").toDouble(),
                                     keys.value("device.band_high_hz").toDouble()};
  m.stand.encoderUncertainty_deg = keys.value("stand.encoder_uncertainty_deg").toDouble();
  m.profileJson = QJsonDocument::fromJson(keys.value("profile.json").toUtf8()).object();
  for (auto it = keys.cbegin(); it != keys.cend(); ++it)
    if (it.key().startsWith("x.")) m.extra[it.key().mid(2)] = it.value();
  return m;
}

QMap<QString, QString> loadMetadataKeys(sql::Connection& c) {
  QMap<QString, QString> keys;
  QSqlQuery q = sql::run(c, QStringLiteral("SELECT key, value FROM metadata"));
  while (q.next()) keys[q.value(0).toString()] = q.value(1).toString();
  return keys;
}

void storeDescriptiveKeys(sql::Connection& c, const QMap<QString, QString>& keys) {
  sql::run(c, QStringLiteral("DELETE FROM metadata WHERE key NOT LIKE 'rb.%'"));
  for (auto it = keys.cbegin(); it != keys.cend(); ++it)
    if (!it.key().startsWith("rb.")) storeKey(c, it.key(), it.value());
}

void storeKey(sql::Connection& c, const QString& key, const QString& value) {
  sql::run(c, QStringLiteral("INSERT OR REPLACE INTO metadata (key, value) VALUES (?, ?)"),
           {key, value});
}

}  // namespace rb::session
