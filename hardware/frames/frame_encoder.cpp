// Encoding of frames as devices send them; layouts: docs/sensor-formats.md.
#include "frames/frame_encoder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "frames/nmea.h"

namespace rb::hw {
namespace {

double orZero(double v) {
  return std::isnan(v) ? 0.0 : v;
}

std::string printf(const char* format, auto... args) {
  char buffer[160];
  const int n = std::snprintf(buffer, sizeof buffer, format, args...);
  return std::string(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
}

// TSS1 sign + 4 digits in hundredths, clamped to the field.
std::string tssField(double value) {
  const long v = std::lround(std::clamp(value * 100.0, -9999.0, 9999.0));
  return printf("%c%04ld", v < 0 ? '-' : ' ', std::labs(v));
}

std::string tss1(const SensorFrame& f, bool corrupt) {
  std::string line = ":000000 " + tssField(orZero(f.heave_m)) + (f.status ? f.status : 'G') +
                     tssField(f.roll_deg) + " " + tssField(orZero(f.pitch_deg));
  if (corrupt) line[16] = 'x';  // TSS1 has no checksum: a damaged digit instead
  return line;
}

std::string timeOfDay(double s) {
  s = std::fmod(std::max(s, 0.0), 86400.0);
  const int h = static_cast<int>(s / 3600), m = static_cast<int>(std::fmod(s, 3600) / 60);
  return printf("%02d%02d%06.3f", h, m, std::fmod(s, 60.0));
}

std::string asciiLine(const SensorFrame& f, const AsciiLayout& a) {
  const int columns = std::max(a.rollColumn, a.pitchColumn) + 1;
  std::string line;
  for (int c = 0; c < columns; ++c) {
    if (c) line += a.separator;
    const double v = c == a.rollColumn    ? f.roll_deg
                     : c == a.pitchColumn ? orZero(f.pitch_deg)
                                          : 0.0;
    line += printf("%.4f", v / a.scale);
  }
  return line;
}

std::string nmeaBody(const SensorFrame& f, SensorFormat format, double tod) {
  const double roll = f.roll_deg, pitch = orZero(f.pitch_deg), heading = orZero(f.heading_deg),
               heave = orZero(f.heave_m);
  switch (format) {
    case SensorFormat::Phtro:
      return printf("PHTRO,%.2f,%c,%.2f,%c", std::fabs(pitch), pitch < 0 ? 'P' : 'M',
                    std::fabs(roll), roll < 0 ? 'B' : 'T');
    case SensorFormat::Ptnthpr:
      return printf("PTNTHPR,%.1f,N,%.2f,N,%.2f,N", heading, pitch, roll);
    case SensorFormat::Prdid:
      return printf("PRDID,%.2f,%.2f,%.2f", pitch, roll, heading);
    case SensorFormat::Pashr:
      return printf("PASHR,%s,%06.2f,T,%+06.2f,%+06.2f,%+06.2f,0.050,0.050,0.100,1,0",
                    timeOfDay(tod).c_str(), heading, roll, pitch, heave);
    case SensorFormat::Psxn23:
      return printf("PSXN,23,%.2f,%.2f,%.2f,%.2f", roll, pitch, heading, heave);
    case SensorFormat::Xdr:
      return printf("YXXDR,A,%.2f,D,PITCH,A,%.2f,D,ROLL", pitch, roll);
    default:
      return {};
  }
}

}  // namespace

std::string encodeSensorFrame(const SensorFrame& frame, const EncodeOptions& options,
                              double timeOfDay_s) {
  std::string line;
  if (options.format == SensorFormat::Tss1)
    line = tss1(frame, options.corruptChecksum);
  else if (options.format == SensorFormat::Ascii)
    line = asciiLine(frame, options.ascii);
  else
    line = nmea::wrap(nmeaBody(frame, options.format, timeOfDay_s), options.corruptChecksum);
  if (options.format == SensorFormat::Ascii && options.corruptChecksum) line.front() = '?';
  return line + "\r\n";
}

}  // namespace rb::hw
