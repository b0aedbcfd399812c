#include "io/csv_reader.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <sstream>

#include "dsp/huge_pages.h"
#include "io/file_text.h"
#include "io/iso_time.h"

namespace rb::io {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return out;
}

bool isTimeLikeName(std::string_view name) {
  static const std::array<std::string_view, 14> names = {
      "time",     "t",       "time_s",  "t_s",       "timestamp", "utc",       "utc_iso",
      "datetime", "seconds", "t_rel_s", "elapsed_s", "time_sec",  "date_time", "host_time_s"};
  const std::string n = lower(name);
  return std::find(names.begin(), names.end(), n) != names.end() || n.starts_with("time");
}

char detectDelimiter(std::string_view header) {
  if (header.find('\t') != std::string_view::npos) return '\t';
  if (header.find(';') != std::string_view::npos) return ';';
  return ',';
}

std::vector<std::string_view> splitFields(std::string_view line, char delimiter) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(delimiter, start);
    fields.push_back(trim(line.substr(start, end == std::string_view::npos ? end : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return fields;
}

// Plain decimals ([-]digits[.digits], the loggers' usual form) without from_chars: with at most
// 2^53 as the digits' integer m and at most 22 decimals k, m and 10^k are exact doubles and one
// IEEE division rounds m / 10^k correctly, i.e. to the value from_chars gives (Clinger, "How to
// read floating point numbers accurately", PLDI 1990, the fast path).
// scanPlainDecimal reads one from p up to the first byte that cannot continue it and returns
// where it stopped, or nullptr when what is there is not one (from_chars then decides). A value
// through an out-parameter, not an optional: the optional's 16 bytes, stored at once and read back
// by halves, stalled store forwarding on every field.
const char* scanPlainDecimal(const char* p, const char* const end, bool decimalComma, double& out) {
  static constexpr double kPowers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const bool negative = p != end && *p == '-';
  if (negative) ++p;
  std::uint64_t m = 0;
  int digits = 0, decimals = 0;
  const auto take = [&](bool fraction) {
    const char* first = p;
    for (; p != end && static_cast<unsigned>(*p - '0') < 10; ++p, ++digits) {
      if (digits >= 18) return false;  // m may exceed 2^53 beyond 15 digits: checked below
      m = m * 10 + static_cast<unsigned>(*p - '0');
    }
    if (fraction) decimals = static_cast<int>(p - first);
    return p != first;
  };
  if (!take(false)) return nullptr;
  if (p != end && (*p == '.' || (decimalComma && *p == ','))) {
    ++p;
    if (!take(true)) return nullptr;
  }
  if (m > (std::uint64_t{1} << 53) || decimals > 22) return nullptr;
  const double v = static_cast<double>(m) / kPowers[decimals];
  out = negative ? -v : v;
  return p;
}

// The whole of s a plain decimal.
bool plainDecimal(std::string_view s, bool decimalComma, double& out) {
  const char* const end = s.data() + s.size();
  double v = 0.0;
  if (scanPlainDecimal(s.data(), end, decimalComma, v) != end) return false;
  out = v;
  return true;
}

// The number in s (a decimal comma accepted when decimalComma), else false.
bool parseNumber(std::string_view s, bool decimalComma, double& value) {
  if (s.empty()) return false;
  if (plainDecimal(s, decimalComma, value)) return true;
  if (s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) return false;  // "+-5"
  }
  std::array<char, 64> buffer;  // filled only for a decimal comma
  if (decimalComma && s.find(',') != std::string_view::npos) {
    if (s.size() >= buffer.size()) return false;
    std::copy(s.begin(), s.end(), buffer.begin());
    std::replace(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(s.size()), ',', '.');
    s = std::string_view(buffer.data(), s.size());
  }
  double parsed = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), parsed);
  if (ec != std::errc() || ptr != s.data() + s.size()) return false;
  value = parsed;
  return true;
}

bool isNumber(std::string_view s, bool decimalComma) {
  double unused = 0.0;
  return parseNumber(s, decimalComma, unused);
}

// Called with the count of leading bytes the parser has passed and will not read again.
using ConsumedFn = std::function<void(std::size_t)>;

class Parser {
 public:
  Parser(std::string_view text, const std::string& source, const CsvOptions& options,
         ConsumedFn consumed = {})
      : text_(text), source_(source), options_(options), consumed_(std::move(consumed)) {}

  AngleRecord run() {
    checkNotBinary();
    readHeader();
    if (!nextDataLine()) fail(lineNo_ + 1, "no data rows after the header");
    chooseColumns(splitFields(line_, record_.delimiter));
    reserveRows();
    parseRow();
    while (true) {
      if (consumed_ && pos_ - reported_ >= kReportEvery) consumed_(reported_ = lineStart_);
      if (fastRow()) continue;
      if (!nextDataLine()) break;
      parseRow();
    }
    record_.rows = record_.series.size();
    return std::move(record_);
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    std::ostringstream msg;
    msg << source_;
    if (line > 0) msg << ":" << line;
    msg << ": " << what;
    throw CsvError(msg.str());
  }

  void checkNotBinary() {
    if (text_.empty()) fail(0, "the file is empty");
    failOnNul(0, std::min(text_.size(), kFirstNulSearch));
    if (text_.starts_with("\xEF\xBB\xBF")) pos_ = 3;  // UTF-8 byte-order mark
  }

  // A NUL byte anywhere makes the file binary. The text's start is searched before anything
  // is read, so that a binary file is named as one rather than by its first odd line; the rest
  // as it is parsed: fastRow refuses a row with a NUL byte and nextLine searches each line it
  // reads. One pass over the text instead of two (a whole-file search first also faulted the
  // mapping in page by page, before the reader maps each stretch in one call: file_text.h).
  static constexpr std::size_t kFirstNulSearch = 64 << 10;
  void failOnNul(std::size_t from, std::size_t to) const {
    const void* nul = std::memchr(text_.data() + from, '\0', to - from);
    if (!nul) return;
    const auto offset = static_cast<const char*>(nul) - text_.data();
    fail(0, "not a text file (NUL byte at offset " + std::to_string(offset) + ")");
  }

  static constexpr std::size_t kReportEvery = 2 << 20;

  // Room for every row the rest of the text can hold at the first row's length (most files
  // have rows of near-equal length): no reallocation and copying while the vectors grow.
  // Capacity never written stays virtual, so a generous estimate costs no memory.
  void reserveRows() {
    const std::size_t rest = text_.size() - lineStart_;
    const std::size_t rows = std::min(rest / 2 + 1, rest / (line_.size() + 1) * 5 / 4 + 16);
    for (auto* column : {&record_.series.time_s, &record_.series.value}) {
      column->reserve(rows);
      dsp::adviseHugePages(column->data(), column->capacity() * sizeof(double));
    }
  }

  bool nextLine() {
    if (pos_ >= text_.size()) return false;
    lineStart_ = pos_;
    const char* const data = text_.data();
    std::size_t stop = pos_;
    while (stop < text_.size() && data[stop] != '\n') ++stop;  // rows of a few dozen bytes
    failOnNul(pos_, stop);
    line_ = text_.substr(pos_, stop - pos_);
    if (!line_.empty() && line_.back() == '\r') line_.remove_suffix(1);
    pos_ = stop + 1;
    ++lineNo_;
    return true;
  }

  bool nextDataLine() {
    while (nextLine())
      if (!trim(line_).empty()) return true;
    return false;
  }

  void readHeader() {
    if (!nextDataLine()) fail(0, "the file is empty");
    headerLine_ = lineNo_;
    record_.delimiter = detectDelimiter(line_);
    record_.decimalComma = record_.delimiter != ',';
    for (auto name : splitFields(line_, record_.delimiter)) header_.emplace_back(name);
    const bool allNumeric = std::all_of(header_.begin(), header_.end(), [&](const std::string& h) {
      return isNumber(h, record_.decimalComma);
    });
    if (allNumeric) fail(lineNo_, "expected a header row of column names, found numbers");
    if (header_.size() < 2) fail(lineNo_, "the header names fewer than 2 columns (time and angle)");
  }

  std::size_t columnNamed(const std::string& name) const {
    for (std::size_t i = 0; i < header_.size(); ++i)
      if (header_[i] == name) return i;
    std::string known;
    for (const auto& h : header_) known += (known.empty() ? "" : ", ") + h;
    fail(headerLine_, "no column named '" + name + "' (columns: " + known + ")");
  }

  void chooseColumns(const std::vector<std::string_view>& first) {
    if (first.size() != header_.size()) fieldCountError(first.size());
    timeIndex_ =
        options_.timeColumn.empty() ? detectTimeColumn(first) : columnNamed(options_.timeColumn);
    record_.isoTime = parseIsoTimestamp(first[timeIndex_]).has_value();
    valueIndex_ =
        options_.valueColumn.empty() ? detectValueColumn(first) : columnNamed(options_.valueColumn);
    record_.timeColumn = header_[timeIndex_];
    record_.valueColumn = header_[valueIndex_];
  }

  std::size_t detectTimeColumn(const std::vector<std::string_view>& first) const {
    for (std::size_t i = 0; i < first.size(); ++i)
      if (parseIsoTimestamp(first[i])) return i;
    for (std::size_t i = 0; i < header_.size(); ++i)
      if (isTimeLikeName(header_[i])) return i;
    return 0;
  }

  std::size_t detectValueColumn(const std::vector<std::string_view>& first) const {
    for (std::size_t i = timeIndex_ + 1; i < first.size(); ++i)
      if (!isTimeLikeName(header_[i]) && isNumber(first[i], record_.decimalComma)) return i;
    fail(lineNo_, "no numeric angle column after the time column '" + header_[timeIndex_] + "'");
  }

  [[noreturn]] void fieldCountError(std::size_t count) const {
    fail(lineNo_,
         std::to_string(count) + " fields, but the header has " + std::to_string(header_.size()));
  }

  double parseTime(std::string_view field) const {
    if (record_.isoTime) {
      const auto t = parseIsoTimestamp(field);
      if (!t)
        fail(lineNo_, "column '" + header_[timeIndex_] + "': '" + std::string(field) +
                          "' is not an ISO-8601 timestamp");
      return *t;
    }
    return parseFinite(field, timeIndex_);
  }

  double parseFinite(std::string_view field, std::size_t column) const {
    double v = 0.0;
    const bool parsed = parseNumber(field, record_.decimalComma, v);
    if (!parsed || !std::isfinite(v)) numberError(field, column, parsed);
    return v;
  }

  [[noreturn]] void numberError(std::string_view field, std::size_t column, bool parsed) const {
    const std::string where = "column '" + header_[column] + "': ";
    if (!parsed)
      fail(lineNo_, where + "'" + std::string(field.substr(0, 40)) + "' is not a number");
    fail(lineNo_, where + "'" + std::string(field) + "' is not a finite number");
  }

  // Splits in place: only the time and angle fields are kept, the others only counted.
  // The usual row in one pass: the time and angle fields read as plain decimals where they stand
  // (scanPlainDecimal), the other fields skipped, the row's end found on the way. False, with
  // nothing changed, for anything else (a blank line, blanks or quotes, ISO time, an exponent, a
  // wrong field count, a NUL byte, a value the checks refuse): parseRow then reads the row and
  // names what is wrong with it.
  bool fastRow() {
    if (record_.isoTime || pos_ >= text_.size()) return false;
    const char* const data = text_.data();
    const char* const stop = data + text_.size();
    const char delimiter = record_.delimiter;
    const std::size_t fields = header_.size();
    double t = 0.0, v = 0.0;
    const char* p = data + pos_;
    for (std::size_t field = 0; field < fields; ++field) {
      if (field == timeIndex_ || field == valueIndex_) {
        double number = 0.0;
        p = scanPlainDecimal(p, stop, record_.decimalComma, number);
        if (!p) return false;
        if (field == timeIndex_) t = number;
        if (field == valueIndex_) v = number;
      } else {
        while (p != stop && *p != delimiter && *p != '\n' && *p != '\r' && *p != '\0') ++p;
      }
      if (field + 1 == fields) break;
      if (p == stop || *p != delimiter) return false;
      ++p;
    }
    if (p != stop && *p == '\r') ++p;
    if (p != stop && *p != '\n') return false;
    auto& s = record_.series;
    if (!(t > s.time_s.back()) || !(std::fabs(v) <= options_.maxAbsValue)) return false;
    s.time_s.push_back(t);
    s.value.push_back(v);
    lineStart_ = pos_;
    pos_ = static_cast<std::size_t>(p - data) + 1;
    ++lineNo_;
    return true;
  }

  // Fields of a few bytes: a plain loop finds their ends faster than a call of memchr each.
  void parseRow() {
    std::string_view timeField, valueField;
    std::size_t count = 0;
    const char* const last = line_.data() + line_.size();
    const char delimiter = record_.delimiter;
    for (const char* start = line_.data();; ++count) {
      const char* end = start;
      while (end != last && *end != delimiter) ++end;
      const std::string_view field(start, static_cast<std::size_t>(end - start));
      if (count == timeIndex_) timeField = field;
      if (count == valueIndex_) valueField = field;
      if (end == last) break;
      start = end + 1;
    }
    ++count;
    if (count != header_.size()) fieldCountError(count);
    const double t = parseTime(trim(timeField));
    const double v = parseFinite(trim(valueField), valueIndex_);
    auto& s = record_.series;
    if (!s.time_s.empty() && !(t > s.time_s.back())) {
      std::ostringstream msg;
      msg.precision(12);
      msg << "time " << t << " s is not after the previous row's " << s.time_s.back()
          << " s (time must increase)";
      fail(lineNo_, msg.str());
    }
    if (std::fabs(v) > options_.maxAbsValue) {
      std::ostringstream msg;
      msg << "column '" << header_[valueIndex_] << "': " << v << " is outside +-"
          << options_.maxAbsValue << " deg";
      fail(lineNo_, msg.str());
    }
    s.time_s.push_back(t);
    s.value.push_back(v);
  }

  std::string_view text_;
  const std::string& source_;
  const CsvOptions& options_;
  ConsumedFn consumed_;
  std::size_t pos_ = 0;
  std::size_t lineStart_ = 0;  // where line_ begins in text_
  std::size_t reported_ = 0;   // bytes handed to consumed_
  std::size_t lineNo_ = 0;
  std::size_t headerLine_ = 0;
  std::string_view line_;
  std::vector<std::string> header_;
  std::size_t timeIndex_ = 0, valueIndex_ = 1;
  AngleRecord record_;
};

}  // namespace

AngleRecord parseAngleRecord(std::string_view text, const std::string& source,
                             const CsvOptions& options) {
  AngleRecord record = Parser(text, source, options).run();
  record.source = source;
  return record;
}

AngleRecord readAngleRecord(const std::string& path, const CsvOptions& options) {
  FileText file(path);
  AngleRecord record = Parser(file.text(), path, options, [&file](std::size_t bytes) {
                         file.consumed(bytes);
                       }).run();
  record.source = path;
  return record;
}

}  // namespace rb::io
