#pragma once
// Generated logger files for the CSV-parse benchmark: a 1 kHz roll log with six columns,
// time_s,roll_deg,pitch_deg,heading_deg,heave_m,stand_roll_deg, in three dialects.
#include <cstddef>
#include <string>

namespace rb::bench {

enum class CsvDialect {
  Seconds,       // ',' delimiter, time in seconds from the start
  IsoTime,       // ',' delimiter, time as 2024-05-14T10:00:00.000Z
  DecimalComma,  // ';' delimiter and decimal commas (Russian-locale software)
};

// rows : data rows after the header, at 1 kHz.
std::string makeCsvText(CsvDialect dialect, std::size_t rows);

}  // namespace rb::bench
