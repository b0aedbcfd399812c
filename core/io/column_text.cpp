#include "io/column_text.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "io/csv_reader.h"

namespace rb::io {
namespace {

std::string_view trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

}  // namespace

std::vector<double> readColumnText(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw CsvError(path + ": is a directory, not a file of values");
  std::ifstream in(path);
  if (!in) throw CsvError(path + ": cannot open");
  std::vector<double> values;
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    const auto text = trimmed(line);
    if (text.empty() || text.front() == '#') continue;
    const auto field = text.substr(0, text.find_first_of(" \t,;"));
    double v = 0;
    const auto [end, err] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (err != std::errc() || end != field.data() + field.size() || !std::isfinite(v))
      throw CsvError(path + ":" + std::to_string(number) + ": '" + std::string(field) +
                     "' is not a number");
    values.push_back(v);
  }
  if (values.empty()) throw CsvError(path + ": no values (only comments or blank lines)");
  return values;
}

}  // namespace rb::io
