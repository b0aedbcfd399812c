#pragma once
// The append-only recording journal: a file of chunks, each
//   "RBJ1" | type (u8) | payload length (u32 LE) | payload | CRC-32 of type+length+payload (u32 LE)
// Types: 'H' header (JSON), 'R' reference samples, 'D' device samples (little-endian doubles),
// 'E' event (JSON), 'F' finish (JSON: outcome, reason). A crash loses at most the chunk being
// written; readJournal() stops at the first damaged chunk and says where.
#include <QFile>
#include <QJsonObject>
#include <cstdint>

#include "recorder/record_sink.h"

namespace rb::hw {

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

class JournalSink : public RecordSink {
 public:
  explicit JournalSink(QString path);  // rb::Error when the file cannot be created
  ~JournalSink() override;
  void begin(const RunHeader& header) override;
  void appendReference(const std::vector<FeedbackSample>& samples) override;
  void appendDevice(const std::vector<SensorSample>& samples) override;
  void appendEvent(const RunEvent& event) override;
  void checkpoint() override;
  void finish(RunOutcome outcome, const QString& reason) override;
  QString location() const override { return file_.fileName(); }

 private:
  void writeChunk(char type, const QByteArray& payload);
  QFile file_;
};

struct JournalContents {
  QJsonObject header;
  std::vector<FeedbackSample> reference;  // t_s, seq, t_us, angle_deg
  std::vector<SensorSample> device;       // t_s, index, roll, pitch, heading, heave
  std::vector<RunEvent> events;
  std::optional<RunOutcome> outcome;  // nullopt: the journal has no finish chunk (a crash)
  QString finishReason;
  std::size_t chunks = 0;
  QString damage;  // empty, or "chunk 17 at byte 40210: CRC mismatch"
};

// rb::Error when the file cannot be opened or does not start with a journal chunk.
JournalContents readJournal(const QString& path);

QJsonObject headerToJson(const RunHeader& header);

}  // namespace rb::hw
