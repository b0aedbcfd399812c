#pragma once
// Import of angle records from delimited text, as labs and loggers write them.
//  - The first line is a header row of column names.
//  - Delimiter: tab, semicolon or comma, detected from the header (tab, then ';', then ',').
//  - With ';' or tab as delimiter, a decimal comma is accepted (Russian-locale software).
//  - Time: seconds, or ISO-8601 UTC timestamps; the named column, else the first column whose
//    first value is an ISO-8601 timestamp, else the first column with a time-like name
//    (time, t, time_s, timestamp, ...), else the first column.
//  - Angle: the named column, else the first numeric column after the time column that is not
//    itself time-like.
// Errors name the file and the line: "dev.csv:17: column 'roll_deg': 'abc' is not a number".
#include <string>
#include <vector>

#include "dsp/error.h"
#include "dsp/series.h"

namespace rb::io {

class CsvError : public rb::Error {
 public:
  using rb::Error::Error;
};

struct CsvOptions {
  std::string timeColumn;      // empty: detect
  std::string valueColumn;     // empty: detect
  double maxAbsValue = 360.0;  // larger magnitudes are refused as absurd for an angle
};

struct AngleRecord {
  dsp::TimedSeries series;  // time in seconds (since 1970 for ISO-8601 time)
  std::size_t rows = 0;     // data rows read: series.size(), also once the samples moved on
  std::string source;       // the file
  std::string timeColumn, valueColumn;
  bool isoTime = false;
  char delimiter = ',';
  bool decimalComma = false;
};

// Throws CsvError naming the file (and the line) when the file cannot be used.
AngleRecord readAngleRecord(const std::string& path, const CsvOptions& options = {});
// The same from text already in memory; `source` names it in messages.
AngleRecord parseAngleRecord(std::string_view text, const std::string& source,
                             const CsvOptions& options = {});

}  // namespace rb::io
