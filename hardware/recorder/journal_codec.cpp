#include "recorder/journal_codec.h"

#include <QtEndian>
#include <cstring>

namespace rb::hw::journal {
namespace {

void put(QByteArray& out, double v) {
  const quint64 bits = qToLittleEndian(std::bit_cast<quint64>(v));
  out.append(reinterpret_cast<const char*>(&bits), 8);
}

double get(const char*& p) {
  quint64 bits;
  std::memcpy(&bits, p, 8);
  p += 8;
  return std::bit_cast<double>(qFromLittleEndian(bits));
}

}  // namespace

QByteArray le32(std::uint32_t v) {
  const std::uint32_t le = qToLittleEndian(v);
  return QByteArray(reinterpret_cast<const char*>(&le), 4);
}

std::uint32_t readLe32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return qFromLittleEndian(v);
}

QByteArray encodeReference(const std::vector<FeedbackSample>& samples) {
  QByteArray out;
  out.reserve(static_cast<qsizetype>(samples.size() * 32));
  for (const auto& s : samples)
    put(out, s.t_s), put(out, static_cast<double>(s.t_us)), put(out, s.seq), put(out, s.angle_deg);
  return out;
}

QByteArray encodeDevice(const std::vector<SensorSample>& samples) {
  QByteArray out;
  out.reserve(static_cast<qsizetype>(samples.size() * 48));
  for (const auto& s : samples)
    put(out, s.t_s), put(out, static_cast<double>(s.index)), put(out, s.roll_deg),
        put(out, s.pitch_deg), put(out, s.heading_deg), put(out, s.heave_m);
  return out;
}

bool decodeReference(const QByteArray& payload, std::vector<FeedbackSample>& out) {
  if (payload.size() % 32) return false;
  const char* p = payload.constData();
  for (qsizetype i = 0; i < payload.size() / 32; ++i) {
    FeedbackSample s;
    s.t_s = get(p);
    s.t_us = static_cast<std::int64_t>(get(p));
    s.seq = static_cast<std::uint32_t>(get(p));
    s.angle_deg = get(p);
    out.push_back(s);
  }
  return true;
}

bool decodeDevice(const QByteArray& payload, std::vector<SensorSample>& out) {
  if (payload.size() % 48) return false;
  const char* p = payload.constData();
  for (qsizetype i = 0; i < payload.size() / 48; ++i) {
    SensorSample s;
    s.t_s = get(p);
    s.index = static_cast<std::uint64_t>(get(p));
    s.roll_deg = get(p), s.pitch_deg = get(p), s.heading_deg = get(p), s.heave_m = get(p);
    out.push_back(s);
  }
  return true;
}

}  // namespace rb::hw::journal
