#pragma once
// Little-endian sample payloads of the journal's 'R' and 'D' chunks (internal to the journal).
#include <QByteArray>
#include <cstdint>
#include <vector>

#include "drivers/samples.h"

namespace rb::hw::journal {

QByteArray le32(std::uint32_t v);
std::uint32_t readLe32(const char* p);
// 'R': per sample t_s, t_us, seq, angle_deg (4 x 8 bytes). 'D': t_s, index, roll, pitch,
// heading, heave (6 x 8 bytes). Doubles as IEEE-754 little-endian.
QByteArray encodeReference(const std::vector<FeedbackSample>& samples);
QByteArray encodeDevice(const std::vector<SensorSample>& samples);
bool decodeReference(const QByteArray& payload, std::vector<FeedbackSample>& out);
bool decodeDevice(const QByteArray& payload, std::vector<SensorSample>& out);

}  // namespace rb::hw::journal
