#include "frames/nmea.h"

#include <charconv>
#include <cstdio>

namespace rb::hw::nmea {
namespace {

bool printable(std::string_view s) {
  for (unsigned char c : s)
    if (c < 0x20 || c > 0x7E) return false;
  return true;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

void setWhy(std::string* why, const char* text) {
  if (why) *why = text;
}

}  // namespace

std::uint8_t checksum(std::string_view body) {
  std::uint8_t sum = 0;
  for (char c : body) sum ^= static_cast<std::uint8_t>(c);
  return sum;
}

std::optional<Sentence> unwrap(std::string_view line, bool requireChecksum, std::string* why) {
  if (line.empty() || line.front() != '$') return setWhy(why, "no '$'"), std::nullopt;
  if (!printable(line)) return setWhy(why, "bad characters"), std::nullopt;
  const auto star = line.find('*');
  if (star == std::string_view::npos) {
    if (requireChecksum) return setWhy(why, "no checksum"), std::nullopt;
    return Sentence{line.substr(1), false};
  }
  if (star + 3 != line.size()) return setWhy(why, "length"), std::nullopt;
  const int hi = hexDigit(line[star + 1]), lo = hexDigit(line[star + 2]);
  if (hi < 0 || lo < 0) return setWhy(why, "checksum digits"), std::nullopt;
  const auto body = line.substr(1, star - 1);
  if (checksum(body) != hi * 16 + lo) return setWhy(why, "checksum"), std::nullopt;
  return Sentence{body, true};
}

std::string wrap(std::string_view body, bool corruptChecksum) {
  std::uint8_t sum = checksum(body);
  if (corruptChecksum) sum ^= 0x5A;
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X", sum);
  std::string line;
  line.reserve(body.size() + 4);
  line.push_back('$');
  line.append(body);
  line.append(tail);
  return line;
}

std::vector<std::string_view> splitFields(std::string_view body, char separator) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto end = body.find(separator, start);
    fields.push_back(body.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

std::optional<double> toNumber(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  bool digit = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c >= '0' && c <= '9')
      digit = true;
    else if (!(c == '.' || (c == '-' && i == 0) || c == 'e' || c == 'E' ||
               ((c == '-' || c == '+') && i > 0 && (text[i - 1] == 'e' || text[i - 1] == 'E'))))
      return std::nullopt;
  }
  if (!digit) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace rb::hw::nmea
