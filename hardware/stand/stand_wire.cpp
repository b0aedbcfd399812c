// The stand protocol's lines: docs/stand-protocol.md.
#include "stand/stand_wire.h"

#include <algorithm>
#include <cctype>
#include <charconv>

#include "frames/nmea.h"

namespace rb::hw::wire {
namespace {

std::optional<std::int64_t> toInteger(std::string_view s) {
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<std::vector<double>> numbers(std::string_view text, std::size_t count) {
  const auto fields = nmea::splitFields(text);
  if (fields.size() != count) return std::nullopt;
  std::vector<double> values;
  for (auto f : fields) {
    const auto v = nmea::toNumber(f);
    if (!v) return std::nullopt;
    values.push_back(*v);
  }
  return values;
}

}  // namespace

std::string number(double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : "0";
}

std::string formatFeedback(const Feedback& f) {
  return "#F," + std::to_string(f.seq) + "," + std::to_string(f.t_us) + "," + number(f.angle_deg);
}

std::string formatEvent(const Event& e) {
  return "#E," + std::to_string(e.code) + "," + e.text;
}

std::optional<Feedback> parseFeedback(std::string_view line) {
  if (line.substr(0, 3) != "#F,") return std::nullopt;
  const auto f = nmea::splitFields(line.substr(3));
  if (f.size() != 3) return std::nullopt;
  const auto seq = toInteger(f[0]), t = toInteger(f[1]);
  const auto angle = nmea::toNumber(f[2]);
  if (!seq || !t || !angle || *seq < 0 || *seq > 0xFFFFFFFFll) return std::nullopt;
  return Feedback{static_cast<std::uint32_t>(*seq), *t, *angle};
}

std::optional<Event> parseEvent(std::string_view line) {
  if (line.substr(0, 3) != "#E,") return std::nullopt;
  const auto comma = line.find(',', 3);
  const auto code = toInteger(line.substr(3, comma == std::string_view::npos ? comma : comma - 3));
  if (!code) return std::nullopt;
  return Event{static_cast<int>(*code),
               comma == std::string_view::npos ? "" : std::string(line.substr(comma + 1))};
}

std::string formatLimits(const program::StandLimits& l) {
  return number(l.maxAngle_deg) + "," + number(l.maxRate_dps) + "," + number(l.maxAcc_dps2) + "," +
         number(l.minFrequency_hz) + "," + number(l.maxFrequency_hz);
}

std::optional<program::StandLimits> parseLimits(std::string_view line) {
  const auto v = numbers(line, 5);
  if (!v) return std::nullopt;
  return program::StandLimits{(*v)[0], (*v)[1], (*v)[2], (*v)[3], (*v)[4]};
}

std::string formatStatus(const Status& s) {
  return s.state + "," + number(s.t_s) + "," + number(s.angle_deg) + "," + std::to_string(s.errors);
}

std::optional<Status> parseStatus(std::string_view line) {
  const auto comma = line.find(',');
  if (comma == std::string_view::npos || comma == 0) return std::nullopt;
  const auto v = numbers(line.substr(comma + 1), 3);
  if (!v) return std::nullopt;
  return Status{std::string(line.substr(0, comma)), (*v)[0], (*v)[1], static_cast<int>((*v)[2])};
}

std::vector<std::string> programCommands(const program::StandProgram& p) {
  std::vector<std::string> lines{"PROG:CLR", "PROG:RAMP " + number(p.ramp_s),
                                 "PROG:DUR " + number(p.duration_s)};
  for (const auto& h : p.harmonics)
    lines.push_back("PROG:HARM " + number(h.frequency_hz) + "," + number(h.amplitude_deg) + "," +
                    number(h.phase_rad));
  if (p.waveform) {
    lines.push_back("PROG:WAVE:RATE " + number(p.waveform->rate_hz));
    const auto& v = p.waveform->angle_deg;
    for (std::size_t i = 0; i < v.size(); i += 32) {
      std::string line = "PROG:WAVE:DATA ";
      for (std::size_t j = i; j < std::min(v.size(), i + 32); ++j) {
        if (j > i) line.push_back(',');
        line.append(number(v[j]));
      }
      lines.push_back(line);
    }
  }
  return lines;
}

Tagged splitTag(std::string_view line) {
  if (line.size() < 3 || line[0] != '@') return {std::nullopt, line};
  const auto space = line.find(' ');
  if (space == std::string_view::npos || space > 10) return {std::nullopt, line};
  const auto tag = toInteger(line.substr(1, space - 1));
  if (!tag || *tag < 0 || *tag > 0xFFFFFFFFll) return {std::nullopt, line};
  return {static_cast<std::uint32_t>(*tag), line.substr(space + 1)};
}

std::string withTag(std::uint32_t tag, std::string_view body) {
  std::string out(1, '@');
  out.append(std::to_string(tag)).push_back(' ');
  out.append(body);
  return out;
}

Command parseCommand(std::string_view line) {
  Command c;
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
    line.remove_suffix(1);
  const auto space = line.find(' ');
  for (char ch : line.substr(0, space))
    c.verb += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (space == std::string_view::npos) return c;
  for (auto f : nmea::splitFields(line.substr(space + 1))) {
    const auto v = nmea::toNumber(f);
    if (!v)
      c.badArgument = true;
    else
      c.args.push_back(*v);
  }
  return c;
}

}  // namespace rb::hw::wire
