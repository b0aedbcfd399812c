#pragma once
// ISO-8601 UTC timestamps, as loggers write them: YYYY-MM-DD[T ]hh:mm:ss[.fff][Z|+hh:mm|-hh:mm].
#include <optional>
#include <string_view>

namespace rb::io {

// Seconds since 1970-01-01T00:00:00Z, or nullopt when the text is not such a timestamp.
std::optional<double> parseIsoTimestamp(std::string_view text);

}  // namespace rb::io
