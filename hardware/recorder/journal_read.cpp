#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include "dsp/error.h"
#include "json/program_json.h"
#include "recorder/journal_codec.h"
#include "recorder/journal_sink.h"

namespace rb::hw {
namespace {

std::optional<RunOutcome> outcomeFrom(const QString& name) {
  for (auto o : {RunOutcome::Completed, RunOutcome::Interrupted, RunOutcome::Failed})
    if (runOutcomeName(o) == name) return o;
  return std::nullopt;
}

bool readChunk(JournalContents& c, char type, const QByteArray& payload) {
  const auto json = QJsonDocument::fromJson(payload).object();
  switch (type) {
    case 'H':
      c.header = json;
      return !json.isEmpty();
    case 'R':
      return journal::decodeReference(payload, c.reference);
    case 'D':
      return journal::decodeDevice(payload, c.device);
    case 'E':
      c.events.push_back(
          {json["t_s"].toDouble(), json["kind"].toString(), json["text"].toString()});
      return true;
    case 'F':
      c.outcome = outcomeFrom(json["outcome"].toString());
      c.finishReason = json["reason"].toString();
      return c.outcome.has_value();
    default:
      return false;
  }
}

}  // namespace

QJsonObject headerToJson(const RunHeader& h) {
  const auto& id = h.standIdentity;
  return {{"format", "rollbench-journal"},
          {"version", 1},
          {"started_utc", h.startedUtc.toString(Qt::ISODateWithMs)},
          {"stand", QJsonObject{{"description", h.standDescription},
                                {"vendor", id.vendor},
                                {"model", id.model},
                                {"serial", id.serial},
                                {"firmware", id.firmware},
                                {"limits", json::limitsToJson(h.standLimits)},
                                {"settings", QJsonObject::fromVariantMap(h.standSettings)}}},
          {"sensor", QJsonObject{{"description", h.sensorDescription},
                                 {"format", h.sensorFormat},
                                 {"rate_hz", h.sensorRate_hz},
                                 {"settings", QJsonObject::fromVariantMap(h.sensorSettings)}}},
          {"program", json::programToJson(h.program)},
          {"feedback_rate_hz", h.feedbackRate_hz},
          {"speed", h.speed},
          {"run_start_s", h.runStart_s}};
}

JournalContents readJournal(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw Error(path.toStdString() + ": cannot open (" + file.errorString().toStdString() + ")");
  const QByteArray data = file.readAll();
  JournalContents c;
  qsizetype at = 0;
  while (at < data.size()) {
    const auto where = QString("chunk %1 at byte %2: ").arg(c.chunks + 1).arg(at);
    if (data.size() - at < 13 || data.mid(at, 4) != "RBJ1") {
      c.damage = where + "truncated or no chunk marker";
      break;
    }
    const std::uint32_t length = journal::readLe32(data.constData() + at + 5);
    if (length > static_cast<std::uint64_t>(data.size() - at - 13)) {
      c.damage = where + "truncated";
      break;
    }
    const std::uint32_t stored = journal::readLe32(data.constData() + at + 9 + length);
    if (crc32(data.constData() + at + 4, 5 + length) != stored) {
      c.damage = where + "CRC mismatch";
      break;
    }
    if (!readChunk(c, data[at + 4], data.mid(at + 9, length))) {
      c.damage = where + "bad payload";
      break;
    }
    ++c.chunks;
    at += 13 + length;
  }
  if (c.chunks == 0 || c.header.isEmpty())
    throw Error(path.toStdString() + ": not a RollBench journal (" + c.damage.toStdString() + ")");
  return c;
}

}  // namespace rb::hw
