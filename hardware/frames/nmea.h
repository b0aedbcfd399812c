#pragma once
// NMEA 0183 helpers: XOR checksum, field splitting and strict number parsing.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rb::hw::nmea {

// XOR of the characters between '$' and '*' (exclusive).
std::uint8_t checksum(std::string_view body);

// "$BODY*hh" -> BODY when the checksum matches; nullopt on a bad or (if required) missing one.
struct Sentence {
  std::string_view body;
  bool hadChecksum = false;
};
std::optional<Sentence> unwrap(std::string_view line, bool requireChecksum, std::string* why);

// "$" + body + "*hh" (upper-case hex, no CR LF).
std::string wrap(std::string_view body, bool corruptChecksum = false);

std::vector<std::string_view> splitFields(std::string_view body, char separator = ',');

// A decimal number with optional sign, nothing else; nullopt on empty or bad text.
std::optional<double> toNumber(std::string_view text);

}  // namespace rb::hw::nmea
