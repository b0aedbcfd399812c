// Decoding of one sensor line; layouts and conventions: docs/sensor-formats.md.
#include "frames/frame_parser.h"

#include <algorithm>
#include <cctype>

#include "frames/nmea.h"
#include "io/iso_time.h"

namespace rb::hw {
namespace {

using Fields = std::vector<std::string_view>;

ParseResult bad(std::string reason) {
  return {ParseStatus::Bad, {}, std::move(reason)};
}
ParseResult ignored() {
  return {ParseStatus::Ignored, {}, {}};
}

// Days from 1970-01-01 to y-m-d (proleptic Gregorian), Howard Hinnant's algorithm.
long daysFromCivil(long y, unsigned m, unsigned d) {
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long>(doe) - 719468;
}

bool digitsAt(std::string_view s, std::size_t pos, std::size_t n) {
  if (pos + n > s.size()) return false;
  return std::all_of(s.begin() + pos, s.begin() + pos + n,
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

// "YY+DDD:hh:mm:ss.sss" (OpenRVDAS loggers).
std::optional<double> parseDayOfYearStamp(std::string_view t) {
  if (t.size() < 18 || t[2] != '+' || t[6] != ':' || t[9] != ':' || t[12] != ':')
    return std::nullopt;
  if (!digitsAt(t, 0, 2) || !digitsAt(t, 3, 3) || !digitsAt(t, 7, 2) || !digitsAt(t, 10, 2))
    return std::nullopt;
  const auto seconds = nmea::toNumber(t.substr(13));
  if (!seconds) return std::nullopt;
  auto num = [&](std::size_t pos, std::size_t n) {
    return std::stol(std::string(t.substr(pos, n)));
  };
  const long day = num(3, 3), hour = num(7, 2), minute = num(10, 2);
  if (day < 1 || day > 366 || hour > 23 || minute > 59 || *seconds >= 61) return std::nullopt;
  const long days = daysFromCivil(2000 + num(0, 2), 1, 1) + day - 1;
  return days * 86400.0 + hour * 3600.0 + minute * 60.0 + *seconds;
}

// "hhmmss.sss" -> seconds of the day.
std::optional<double> parseTimeOfDay(std::string_view t) {
  if (t.size() < 6 || !digitsAt(t, 0, 6)) return std::nullopt;
  const auto s = nmea::toNumber(t.substr(4));
  const int h = (t[0] - '0') * 10 + (t[1] - '0'), m = (t[2] - '0') * 10 + (t[3] - '0');
  if (!s || h > 23 || m > 59 || *s >= 61) return std::nullopt;
  return h * 3600.0 + m * 60.0 + *s;
}

std::optional<double> signedDigits(std::string_view s) {  // TSS1: sign (' ', '+' or '-') + 4 digits
  if (s.size() != 5 || !(s[0] == ' ' || s[0] == '+' || s[0] == '-') || !digitsAt(s, 1, 4))
    return std::nullopt;
  const double v = std::stoi(std::string(s.substr(1)));
  return s[0] == '-' ? -v : v;
}

ParseResult parseTss1(std::string_view line) {
  if (line.size() != 25) return bad("length");
  if (line[0] != ':' || line[7] != ' ' || line[19] != ' ') return bad("layout");
  for (std::size_t i = 1; i < 7; ++i)
    if (!std::isxdigit(static_cast<unsigned char>(line[i]))) return bad("acceleration digits");
  const auto heave = signedDigits(line.substr(8, 5)), roll = signedDigits(line.substr(14, 5)),
             pitch = signedDigits(line.substr(20, 5));
  if (!heave || !roll || !pitch) return bad("digits");
  if (!std::isalpha(static_cast<unsigned char>(line[13]))) return bad("status");
  ParseResult r{ParseStatus::Frame, {}, {}};
  r.frame.roll_deg = *roll / 100.0;
  r.frame.pitch_deg = *pitch / 100.0;
  r.frame.heave_m = *heave / 100.0;
  r.frame.status = line[13];
  return r;
}

bool nameMatches(std::string_view name, const std::string& choices) {
  for (const auto choice : nmea::splitFields(choices, '|'))
    if (name.size() == choice.size() &&
        std::equal(name.begin(), name.end(), choice.begin(),
                   [](char a, char b) { return std::toupper(a) == std::toupper(b); }))
      return true;
  return false;
}

ParseResult parseXdr(const Fields& f, const ParserOptions& o) {
  if ((f.size() - 1) % 4 != 0) return bad("transducer fields");
  ParseResult r{ParseStatus::Frame, {}, {}};
  for (std::size_t i = 1; i + 3 < f.size(); i += 4) {
    const bool roll = nameMatches(f[i + 3], o.xdrRollName),
               pitch = nameMatches(f[i + 3], o.xdrPitchName);
    if (!roll && !pitch) continue;
    const auto v = nmea::toNumber(f[i + 1]);
    if (f[i] != "A" || !v) return bad("angle transducer");
    (roll ? r.frame.roll_deg : r.frame.pitch_deg) = *v;
  }
  if (std::isnan(r.frame.roll_deg) && std::isnan(r.frame.pitch_deg)) return ignored();
  return r;
}

// Reads fields by position into the frame; a required field must be a number.
struct FieldMap {
  int roll = -1, pitch = -1, heading = -1, heave = -1;
};

ParseResult readFields(const Fields& f, std::size_t count, FieldMap map) {
  if (f.size() < count) return bad("field count");
  ParseResult r{ParseStatus::Frame, {}, {}};
  auto read = [&](int index, double& out, bool required) {
    if (index < 0) return true;
    if (f[index].empty() && !required) return true;
    const auto v = nmea::toNumber(f[index]);
    if (v) out = *v;
    return v.has_value();
  };
  if (!read(map.roll, r.frame.roll_deg, true) || !read(map.pitch, r.frame.pitch_deg, true) ||
      !read(map.heading, r.frame.heading_deg, false) || !read(map.heave, r.frame.heave_m, false))
    return bad("number");
  return r;
}

ParseResult parsePhtro(const Fields& f) {
  auto r = readFields(f, 5, {3, 1, -1, -1});
  if (r.status != ParseStatus::Frame) return r;
  if (!(f[2] == "M" || f[2] == "P") || !(f[4] == "T" || f[4] == "B")) return bad("sign letters");
  if (f[2] == "P") r.frame.pitch_deg = -r.frame.pitch_deg;  // M: bow up, P: bow down
  if (f[4] == "B") r.frame.roll_deg = -r.frame.roll_deg;    // T: port up, B: port down
  return r;
}

ParseResult parsePashr(const Fields& f) {
  if (f.size() < 2) return bad("field count");
  const auto time = parseTimeOfDay(f[1]);
  if (!time)
    return f[1].find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ") == std::string_view::npos
               ? ignored()
               : bad("time");
  auto r = readFields(f, 7, {4, 5, 2, 6});
  if (r.status == ParseStatus::Frame && f[3] != "T" && !f[3].empty()) return bad("heading flag");
  r.frame.deviceTime_s = *time;
  return r;
}

ParseResult parseNmea(std::string_view line, const ParserOptions& o) {
  std::string why;
  const auto sentence = nmea::unwrap(line, o.requireChecksum, &why);
  if (!sentence) return bad(why);
  const Fields f = nmea::splitFields(sentence->body);
  const auto address = f[0];
  switch (o.format) {
    case SensorFormat::Phtro:
      return address == "PHTRO" ? parsePhtro(f) : ignored();
    case SensorFormat::Ptnthpr:
      return address == "PTNTHPR" ? readFields(f, 7, {5, 3, 1, -1}) : ignored();
    case SensorFormat::Prdid:
      return address == "PRDID" ? readFields(f, 4, {2, 1, 3, -1}) : ignored();
    case SensorFormat::Pashr:
      return address == "PASHR" ? parsePashr(f) : ignored();
    case SensorFormat::Psxn23:
      return address == "PSXN" && f.size() > 1 && f[1] == "23" ? readFields(f, 6, {2, 3, 4, 5})
                                                               : ignored();
    case SensorFormat::Xdr:
      return address.size() == 5 && address.substr(2) == "XDR" ? parseXdr(f, o) : ignored();
    default:
      return ignored();
  }
}

Fields splitAscii(std::string_view line, char separator) {
  if (separator != ' ') return nmea::splitFields(line, separator);
  Fields f;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) f.push_back(line.substr(start, i - start));
  }
  return f;
}

ParseResult parseAscii(std::string_view line, const AsciiLayout& a) {
  if (line.front() == '#') return ignored();
  for (unsigned char c : line)
    if (c < 0x20 && c != '\t') return bad("bad characters");
  const Fields f = splitAscii(line, a.separator);
  const int needed = std::max(a.rollColumn, a.pitchColumn) + 1;
  if (a.rollColumn < 0 || static_cast<int>(f.size()) < needed) return bad("column count");
  ParseResult r = readFields(f, needed, {a.rollColumn, a.pitchColumn, -1, -1});
  r.frame.roll_deg *= a.scale;
  r.frame.pitch_deg *= a.scale;
  return r;
}

void applyAxes(SensorFrame& frame, const AxisOptions& a) {
  if (a.swapRollPitch) std::swap(frame.roll_deg, frame.pitch_deg);
  if (a.invertRoll) frame.roll_deg = -frame.roll_deg;
  if (a.invertPitch) frame.pitch_deg = -frame.pitch_deg;
  frame.roll_deg -= a.rollOffset_deg;
  frame.pitch_deg -= a.pitchOffset_deg;
}

}  // namespace

std::optional<double> takeLoggerTimestamp(std::string_view& line) {
  if (line.empty() || line.front() == '$' || line.front() == ':') return std::nullopt;
  const auto space = line.find(' ');
  if (space == std::string_view::npos || space < 10) return std::nullopt;
  const auto token = line.substr(0, space);
  auto t = parseDayOfYearStamp(token);
  if (!t) t = io::parseIsoTimestamp(token);
  if (t) line.remove_prefix(space + 1);
  return t;
}

ParseResult parseSensorLine(std::string_view line, const ParserOptions& options) {
  const auto loggerTime = takeLoggerTimestamp(line);
  if (line.empty()) return ignored();
  ParseResult r;
  if (options.format == SensorFormat::Tss1)
    r = parseTss1(line);
  else if (options.format == SensorFormat::Ascii)
    r = parseAscii(line, options.ascii);
  else if (line.front() == '#')
    r = ignored();
  else
    r = parseNmea(line, options);
  if (r.status != ParseStatus::Frame) return r;
  applyAxes(r.frame, options.axes);
  r.frame.loggerTime_s = loggerTime;
  return r;
}

}  // namespace rb::hw
