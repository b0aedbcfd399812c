#include "recorder/journal_sink.h"

#include <unistd.h>
#include <QJsonArray>
#include <QJsonDocument>
#include <array>

#include <cstring>

#include "dsp/error.h"
#include "recorder/journal_codec.h"

namespace rb::hw {
namespace {

constexpr char kMagic[4] = {'R', 'B', 'J', '1'};

std::array<std::uint32_t, 256> makeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}

}  // namespace

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) {
  static const auto table = makeCrcTable();
  const auto* p = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

JournalSink::JournalSink(QString path) : file_(std::move(path)) {
  // NewOnly (O_EXCL): of two recordings started onto one path, the second is refused here.
  if (!file_.open(QIODevice::WriteOnly | QIODevice::NewOnly))
    throw Error("JournalSink: cannot create " + file_.fileName().toStdString() + ": " +
                file_.errorString().toStdString());
}

JournalSink::~JournalSink() {
  file_.close();
}

void JournalSink::writeChunk(char type, const QByteArray& payload) {
  QByteArray chunk(kMagic, 4);
  chunk.append(type);
  const auto length = static_cast<std::uint32_t>(payload.size());
  chunk.append(journal::le32(length));
  chunk.append(payload);
  chunk.append(
      journal::le32(crc32(chunk.constData() + 4, static_cast<std::size_t>(chunk.size() - 4))));
  file_.write(chunk);
}

void JournalSink::begin(const RunHeader& header) {
  writeChunk('H', QJsonDocument(headerToJson(header)).toJson(QJsonDocument::Compact));
  checkpoint();
}

void JournalSink::appendReference(const std::vector<FeedbackSample>& samples) {
  if (!samples.empty()) writeChunk('R', journal::encodeReference(samples));
}

void JournalSink::appendDevice(const std::vector<SensorSample>& samples) {
  if (!samples.empty()) writeChunk('D', journal::encodeDevice(samples));
}

void JournalSink::appendEvent(const RunEvent& e) {
  const QJsonObject o{{"t_s", e.t_s}, {"kind", e.kind}, {"text", e.text}};
  writeChunk('E', QJsonDocument(o).toJson(QJsonDocument::Compact));
}

void JournalSink::checkpoint() {
  file_.flush();
  ::fsync(file_.handle());
}

void JournalSink::finish(RunOutcome outcome, const QString& reason) {
  const QJsonObject o{{"outcome", runOutcomeName(outcome)}, {"reason", reason}};
  writeChunk('F', QJsonDocument(o).toJson(QJsonDocument::Compact));
  checkpoint();
}

}  // namespace rb::hw
