#pragma once
// The payload of a chunk: `count` host times then `count` values, IEEE-754 doubles,
// little-endian. Its CRC-32 (IEEE 802.3, as zlib) covers stream id, sequence number and sample
// count (each as 8 bytes little-endian) followed by the payload, so a chunk moved to another
// stream or position fails its check too.
#include <QByteArray>
#include <cstdint>
#include <span>
#include <vector>

namespace rb::session {

std::uint32_t crc32(std::span<const char> bytes, std::uint32_t crc = 0);

QByteArray encodeChunk(std::span<const double> time_s, std::span<const double> value);
std::uint32_t chunkCrc(qint64 streamId, qint64 seq, qint64 count, const QByteArray& payload);

struct DecodedChunk {
  std::vector<double> time_s, value;
};
// False when the payload's size does not hold `count` samples.
bool decodeChunk(const QByteArray& payload, qint64 count, DecodedChunk& out);

}  // namespace rb::session
