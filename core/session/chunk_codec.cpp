#include "session/chunk_codec.h"

#include <QtEndian>
#include <array>
#include <cstring>

namespace rb::session {
namespace {

constexpr std::array<std::uint32_t, 256> makeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}
constexpr auto kCrcTable = makeCrcTable();

void putDouble(char* out, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  qToLittleEndian(bits, out);
}

double getDouble(const char* in) {
  const auto bits = qFromLittleEndian<std::uint64_t>(in);
  double v = 0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

void appendInt64(QByteArray& out, qint64 v) {
  char bytes[8];
  qToLittleEndian(v, bytes);
  out.append(bytes, 8);
}

}  // namespace

std::uint32_t crc32(std::span<const char> bytes, std::uint32_t crc) {
  crc = ~crc;
  for (char b : bytes) crc = kCrcTable[(crc ^ static_cast<unsigned char>(b)) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

QByteArray encodeChunk(std::span<const double> time_s, std::span<const double> value) {
  QByteArray out(static_cast<qsizetype>(16 * time_s.size()), Qt::Uninitialized);
  char* p = out.data();
  for (double t : time_s) putDouble(p, t), p += 8;
  for (double v : value) putDouble(p, v), p += 8;
  return out;
}

std::uint32_t chunkCrc(qint64 streamId, qint64 seq, qint64 count, const QByteArray& payload) {
  QByteArray header;
  appendInt64(header, streamId);
  appendInt64(header, seq);
  appendInt64(header, count);
  const std::uint32_t crc = crc32(std::span<const char>(header.constData(), header.size()));
  return crc32(std::span<const char>(payload.constData(), payload.size()), crc);
}

bool decodeChunk(const QByteArray& payload, qint64 count, DecodedChunk& out) {
  if (count < 0 || payload.size() != 16 * count) return false;
  const auto n = static_cast<std::size_t>(count);
  out.time_s.resize(n);
  out.value.resize(n);
  const char* p = payload.constData();
  for (std::size_t i = 0; i < n; ++i) out.time_s[i] = getDouble(p + 8 * i);
  for (std::size_t i = 0; i < n; ++i) out.value[i] = getDouble(p + 8 * (n + i));
  return true;
}

}  // namespace rb::session
