#include <array>
#include <utility>

#include "frames/sensor_frame.h"

namespace rb::hw {
namespace {

constexpr std::array<std::pair<SensorFormat, const char*>, 8> kNames{{
    {SensorFormat::Tss1, "tss1"},
    {SensorFormat::Phtro, "phtro"},
    {SensorFormat::Ptnthpr, "ptnthpr"},
    {SensorFormat::Prdid, "prdid"},
    {SensorFormat::Pashr, "pashr"},
    {SensorFormat::Psxn23, "psxn23"},
    {SensorFormat::Xdr, "xdr"},
    {SensorFormat::Ascii, "ascii"},
}};

}  // namespace

std::string formatName(SensorFormat format) {
  for (const auto& [f, name] : kNames)
    if (f == format) return name;
  return "unknown";
}

std::optional<SensorFormat> parseFormatName(std::string_view name) {
  for (const auto& [f, n] : kNames)
    if (name == n) return f;
  return std::nullopt;
}

std::vector<SensorFormat> allFormats() {
  std::vector<SensorFormat> formats;
  for (const auto& entry : kNames) formats.push_back(entry.first);
  return formats;
}

}  // namespace rb::hw
