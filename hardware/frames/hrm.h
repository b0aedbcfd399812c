#pragma once
// The HRM sentence of IEC 61162-1 (heel angle, roll period and roll amplitude), as an electronic
// inclinometer to IMO MSC.363(92) sends it to the voyage data recorder:
//   $--HRM,heel,roll_period,roll_amp_port,roll_amp_stbd,status,peak_port,peak_stbd,
//          reset_utc,reset_day,reset_month*hh
// Heel in degrees, positive to starboard (RollBench's roll sign); period in seconds; amplitudes
// in degrees, positive numbers. Status A valid, V invalid. The first five fields are required;
// the peak-hold and reset fields may be empty. Plain C++, no Qt.
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "frames/sensor_frame.h"

namespace rb::hw {

struct HrmFrame {
  double heel_deg = std::nan("");
  double rollPeriod_s = std::nan("");
  double rollAmplitudePort_deg = std::nan("");
  double rollAmplitudeStarboard_deg = std::nan("");
  char status = 'V';
  double peakHoldPort_deg = std::nan("");
  double peakHoldStarboard_deg = std::nan("");
  std::string resetUtc;  // hhmmss.ss as sent, empty when absent
  int resetDay = 0, resetMonth = 0;
  std::string talker;                  // "II", "HE", ...
  std::optional<double> loggerTime_s;  // a logger's timestamp before the '$'
};

struct HrmParseResult {
  ParseStatus status = ParseStatus::Bad;  // Frame (valid or status V), Bad, or Ignored
  HrmFrame frame;
  std::string reason;  // why Bad: "checksum", "field count 7", "field 2 (roll period)", ...
};

// One line without CR LF; never throws. Another sentence type is Ignored, not Bad.
HrmParseResult parseHrmLine(std::string_view line, bool requireChecksum = true);

// "$IIHRM,...*hh": the 10-field form; NaN values become empty fields.
std::string encodeHrm(const HrmFrame& frame, std::string_view talker = "II");

}  // namespace rb::hw
