#include "csv_text.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace rb::bench {
namespace {

struct Dialect {
  char delimiter;
  char decimal;
  bool iso;
};

Dialect dialectOf(CsvDialect d) {
  switch (d) {
    case CsvDialect::Seconds:
      return {',', '.', false};
    case CsvDialect::IsoTime:
      return {',', '.', true};
    case CsvDialect::DecimalComma:
      return {';', ',', false};
  }
  return {',', '.', false};
}

void appendFixed(std::string& out, double value, int decimals, char decimal) {
  std::array<char, 32> buffer{};
  const auto res = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                 std::chars_format::fixed, decimals);
  for (char* c = buffer.data(); c != res.ptr; ++c) out.push_back(*c == '.' ? decimal : *c);
}

// 2024-05-14T10:00:00.000Z plus `ms` milliseconds (the log stays within one day).
void appendIsoTime(std::string& out, std::size_t ms) {
  const std::size_t s = ms / 1000;
  std::array<char, 32> buffer{};
  const int len = std::snprintf(buffer.data(), buffer.size(), "2024-05-14T%02zu:%02zu:%02zu.%03zuZ",
                                10 + s / 3600, s / 60 % 60, s % 60, ms % 1000);
  out.append(buffer.data(), static_cast<std::size_t>(len));
}

}  // namespace

std::string makeCsvText(CsvDialect dialect, std::size_t rows) {
  const Dialect d = dialectOf(dialect);
  const char sep = d.delimiter;
  std::string out = std::string("time_s") + sep + "roll_deg" + sep + "pitch_deg" + sep +
                    "heading_deg" + sep + "heave_m" + sep + "stand_roll_deg\n";
  out.reserve(rows * 80);
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = static_cast<double>(i) / 1000.0;
    const double roll = 10.0 * std::sin(0.4274 * t) + 4.0 * std::sin(0.6614 * t + 1.9);
    if (d.iso)
      appendIsoTime(out, i);
    else
      appendFixed(out, t, 3, d.decimal);
    const double columns[] = {roll + 0.1, 2.5 * std::sin(0.9 * t), 183.0 + 0.5 * std::sin(0.05 * t),
                              1.2 * std::sin(0.7 * t), roll};
    for (double v : columns) {
      out.push_back(sep);
      appendFixed(out, v, 6, d.decimal);
    }
    out.push_back('\n');
  }
  return out;
}

}  // namespace rb::bench
