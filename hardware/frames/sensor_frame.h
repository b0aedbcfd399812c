#pragma once
// One decoded sensor frame and the options that turn a format's fields into RollBench's axes.
// Plain C++: no Qt, so the parsers can be fuzzed and tested alone.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace rb::hw {

// The formats RollBench reads and writes. Layouts, axes and signs: docs/sensor-formats.md.
enum class SensorFormat { Tss1, Phtro, Ptnthpr, Prdid, Pashr, Psxn23, Xdr, Ascii };

std::string formatName(SensorFormat format);  // "tss1", "phtro", ... as on the command line
std::optional<SensorFormat> parseFormatName(std::string_view name);
std::vector<SensorFormat> allFormats();

// RollBench's convention: roll positive with the starboard side down (port side up), pitch
// positive bow up. Formats whose native sign differs are flipped by the parser (documented per
// format); `invertRoll`/`invertPitch` flip again for a sensor mounted the other way round.
struct AxisOptions {
  bool swapRollPitch = false;  // sensor mounted turned by 90 degrees
  bool invertRoll = false;
  bool invertPitch = false;
  double rollOffset_deg = 0.0;  // mounting offset, subtracted after the sign convention
  double pitchOffset_deg = 0.0;
};

// Configurable delimited ASCII: "roll;pitch" or "t,roll,pitch,..." lines.
struct AsciiLayout {
  char separator = ',';
  int rollColumn = 0;   // 0-based column index
  int pitchColumn = 1;  // -1: no pitch
  double scale = 1.0;   // value * scale = degrees
};

struct ParserOptions {
  SensorFormat format = SensorFormat::Tss1;
  AxisOptions axes;
  AsciiLayout ascii;
  bool requireChecksum = true;            // NMEA: reject sentences without "*hh"
  std::string xdrRollName = "ROLL|HEEL";  // XDR transducer names, "|" between choices
  std::string xdrPitchName = "PITCH|TRIM";
};

// A decoded frame. Angles in degrees after the axis options; NaN where the format has none.
struct SensorFrame {
  double roll_deg = std::nan("");
  double pitch_deg = std::nan("");
  double heading_deg = std::nan("");
  double heave_m = std::nan("");
  std::optional<double> loggerTime_s;  // a logger's timestamp prefix (seconds since 1970)
  std::optional<double> deviceTime_s;  // the sentence's own time of day, seconds since 00:00
  char status = 0;                     // TSS1 status letter, 0 when the format has none
};

enum class ParseStatus { Frame, Bad, Ignored };  // Ignored: another sentence type, not an error

struct ParseResult {
  ParseStatus status = ParseStatus::Bad;
  SensorFrame frame;
  std::string reason;  // why a frame is Bad: "checksum", "length", "field 3", ...
};

}  // namespace rb::hw
