#pragma once
// Encoding of one frame in a sensor format, with CR LF, as a device sends it. Used by SimSensor
// and the emulator; parseSensorLine(encodeSensorFrame(f)) gives f back to the format's resolution.
#include <string>

#include "frames/sensor_frame.h"

namespace rb::hw {

struct EncodeOptions {
  SensorFormat format = SensorFormat::Tss1;
  AsciiLayout ascii;
  bool corruptChecksum = false;  // fault injection: a wrong "*hh"
};

// roll/pitch in RollBench's convention (the encoder applies the format's native sign);
// heading and heave are written as 0 where NaN. timeOfDay_s feeds $PASHR's time field.
std::string encodeSensorFrame(const SensorFrame& frame, const EncodeOptions& options,
                              double timeOfDay_s = 0.0);

}  // namespace rb::hw
