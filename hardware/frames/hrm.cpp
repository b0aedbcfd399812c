#include "frames/hrm.h"

#include <cstdio>

#include "frames/frame_parser.h"
#include "frames/nmea.h"

namespace rb::hw {
namespace {

constexpr const char* kFieldNames[] = {
    "heel",      "roll period",    "roll amplitude port", "roll amplitude starboard",
    "status",    "peak hold port", "peak hold starboard", "reset time",
    "reset day", "reset month"};

HrmParseResult bad(std::string reason) {
  HrmParseResult r;
  r.status = ParseStatus::Bad;
  r.reason = std::move(reason);
  return r;
}

std::string fieldReason(std::size_t index) {
  return "field " + std::to_string(index + 1) + " (" + kFieldNames[index] + ")";
}

// An optional number: empty is NaN; bad text fails.
bool number(std::string_view text, double& out) {
  if (text.empty()) return true;
  const auto v = nmea::toNumber(text);
  if (!v) return false;
  out = *v;
  return true;
}

bool wholeNumber(std::string_view text, int low, int high, int& out) {
  if (text.empty()) return true;
  const auto v = nmea::toNumber(text);
  if (!v || *v != std::floor(*v) || *v < low || *v > high) return false;
  out = static_cast<int>(*v);
  return true;
}

std::string formatted(double v, const char* format) {
  if (std::isnan(v)) return {};
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

}  // namespace

HrmParseResult parseHrmLine(std::string_view line, bool requireChecksum) {
  const auto loggerTime = takeLoggerTimestamp(line);
  std::string why;
  const auto sentence = nmea::unwrap(line, requireChecksum, &why);
  if (!sentence) return bad(why);
  const auto fields = nmea::splitFields(sentence->body);
  if (fields.empty() || fields[0].size() != 5 || fields[0].substr(2) != "HRM") {
    HrmParseResult other;
    other.status = ParseStatus::Ignored;
    return other;
  }
  const std::size_t count = fields.size() - 1;
  if (count != 5 && count != 10) return bad("field count " + std::to_string(count));
  HrmParseResult r;
  auto& f = r.frame;
  f.talker = std::string(fields[0].substr(0, 2));
  f.loggerTime_s = loggerTime;
  double* numbers[] = {&f.heel_deg, &f.rollPeriod_s, &f.rollAmplitudePort_deg,
                       &f.rollAmplitudeStarboard_deg};
  for (std::size_t i = 0; i < 4; ++i)
    if (!number(fields[i + 1], *numbers[i])) return bad(fieldReason(i));
  const auto status = fields[5];
  if (status != "A" && status != "V") return bad(fieldReason(4));
  f.status = status[0];
  if (f.status == 'A' && std::isnan(f.heel_deg))
    return bad(fieldReason(0) + " empty with status A");
  if (f.rollPeriod_s < 0) return bad(fieldReason(1) + " negative");
  if (f.rollAmplitudePort_deg < 0 || f.rollAmplitudeStarboard_deg < 0)
    return bad(fieldReason(f.rollAmplitudePort_deg < 0 ? 2 : 3) + " negative");
  if (std::fabs(f.heel_deg) > 90) return bad(fieldReason(0) + " beyond 90 degrees");
  if (count == 10) {
    if (!number(fields[6], f.peakHoldPort_deg)) return bad(fieldReason(5));
    if (!number(fields[7], f.peakHoldStarboard_deg)) return bad(fieldReason(6));
    f.resetUtc = std::string(fields[8]);
    if (!f.resetUtc.empty() && !nmea::toNumber(fields[8])) return bad(fieldReason(7));
    if (!wholeNumber(fields[9], 1, 31, f.resetDay)) return bad(fieldReason(8));
    if (!wholeNumber(fields[10], 1, 12, f.resetMonth)) return bad(fieldReason(9));
  }
  r.status = ParseStatus::Frame;
  return r;
}

std::string encodeHrm(const HrmFrame& f, std::string_view talker) {
  std::string body = std::string(talker) + "HRM";
  const std::string parts[] = {formatted(f.heel_deg, "%.1f"),
                               formatted(f.rollPeriod_s, "%.1f"),
                               formatted(f.rollAmplitudePort_deg, "%.1f"),
                               formatted(f.rollAmplitudeStarboard_deg, "%.1f"),
                               std::string(1, f.status == 'A' ? 'A' : 'V'),
                               formatted(f.peakHoldPort_deg, "%.1f"),
                               formatted(f.peakHoldStarboard_deg, "%.1f"),
                               f.resetUtc,
                               f.resetDay ? std::to_string(f.resetDay) : std::string(),
                               f.resetMonth ? std::to_string(f.resetMonth) : std::string()};
  for (const auto& p : parts) body += "," + p;
  return nmea::wrap(body);
}

}  // namespace rb::hw
