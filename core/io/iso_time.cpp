#include "io/iso_time.h"

#include <cstdint>

namespace rb::io {
namespace {

bool digits(std::string_view s, std::size_t pos, std::size_t count, int& value) {
  if (pos + count > s.size()) return false;
  value = 0;
  for (std::size_t i = pos; i < pos + count; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    value = value * 10 + (s[i] - '0');
  }
  return true;
}

// Days from 1970-01-01 to y-m-d in the proleptic Gregorian calendar (H. Hinnant's algorithm).
std::int64_t daysFromCivil(int y, int m, int d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy =
      (153 * static_cast<unsigned>(m + (m > 2 ? -3 : 9)) + 2) / 5 + static_cast<unsigned>(d) - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

bool parseZone(std::string_view s, std::size_t pos, int& offsetSeconds) {
  offsetSeconds = 0;
  if (pos == s.size()) return true;  // no zone: taken as UTC
  if (s[pos] == 'Z' || s[pos] == 'z') return pos + 1 == s.size();
  if (s[pos] != '+' && s[pos] != '-') return false;
  int hh = 0, mm = 0;
  if (!digits(s, pos + 1, 2, hh)) return false;
  std::size_t next = pos + 3;
  if (next < s.size() && s[next] == ':') ++next;
  if (next < s.size() && !digits(s, next, 2, mm)) return false;
  if (next < s.size()) next += 2;
  if (next != s.size() || hh > 23 || mm > 59) return false;
  offsetSeconds = (s[pos] == '-' ? -1 : 1) * (hh * 3600 + mm * 60);
  return true;
}

}  // namespace

std::optional<double> parseIsoTimestamp(std::string_view s) {
  int year, month, day, hour, minute, second;
  if (s.size() < 19 || s[4] != '-' || s[7] != '-' || (s[10] != 'T' && s[10] != ' ') ||
      s[13] != ':' || s[16] != ':')
    return std::nullopt;
  if (!digits(s, 0, 4, year) || !digits(s, 5, 2, month) || !digits(s, 8, 2, day) ||
      !digits(s, 11, 2, hour) || !digits(s, 14, 2, minute) || !digits(s, 17, 2, second))
    return std::nullopt;
  if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second > 60)
    return std::nullopt;
  std::size_t pos = 19;
  double fraction = 0.0;
  if (pos < s.size() && (s[pos] == '.' || s[pos] == ',')) {
    double scale = 0.1;
    ++pos;
    const std::size_t first = pos;
    for (; pos < s.size() && s[pos] >= '0' && s[pos] <= '9'; ++pos, scale *= 0.1)
      fraction += (s[pos] - '0') * scale;
    if (pos == first) return std::nullopt;
  }
  int offset = 0;
  if (!parseZone(s, pos, offset)) return std::nullopt;
  const auto days = daysFromCivil(year, month, day);
  const auto whole = days * 86400 + hour * 3600 + minute * 60 + second - offset;
  return static_cast<double>(whole) + fraction;
}

}  // namespace rb::io
