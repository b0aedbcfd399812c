#pragma once
// Decoding of one line of a sensor format (no CR LF). Never throws on bad input: a frame of the
// wrong length, bad characters or a wrong checksum comes back as ParseStatus::Bad with a reason.
#include <string_view>

#include "frames/sensor_frame.h"

namespace rb::hw {

ParseResult parseSensorLine(std::string_view line, const ParserOptions& options);

// A logger's timestamp at the start of a line: ISO-8601 ("2014-08-01T00:00:00.814000Z ") or the
// OpenRVDAS "YY+DDD:hh:mm:ss.sss " form. Returns seconds since 1970 and removes it from `line`.
std::optional<double> takeLoggerTimestamp(std::string_view& line);

}  // namespace rb::hw
