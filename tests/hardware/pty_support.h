#pragma once
// Helpers of the pseudo-terminal tests: programs, waiting, sequence checks.
#include <QFile>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <vector>

#include "program/stand_program.h"

namespace rb::hw::test {

inline program::StandProgram rollProgram(double duration_s, double ramp_s) {
  program::StandProgram p;
  p.harmonics = {{0.1, 5.0, 0.0}, {0.23, 2.0, 1.0}, {0.41, 0.8, 2.0}};
  p.duration_s = duration_s;
  p.ramp_s = ramp_s;
  return p;
}

// True when `received` is one contiguous run of `sent`: nothing lost, duplicated or reordered.
inline bool contiguousIn(const std::vector<double>& sent, const std::vector<double>& received) {
  if (received.empty() || received.size() > sent.size()) return false;
  for (std::size_t k = 0; k + received.size() <= sent.size(); ++k)
    if (std::equal(received.begin(), received.end(), sent.begin() + static_cast<long>(k)))
      return true;
  return false;
}

// A line of the emulator's command log: "REAL_S DEVICE_S COMMAND".
struct LoggedCommand {
  double real_s = 0.0, device_s = 0.0;
  QString command;
};

inline std::vector<LoggedCommand> readCommandLog(const QString& path) {
  std::vector<LoggedCommand> out;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return out;
  while (!f.atEnd()) {
    const QString line = QString::fromUtf8(f.readLine()).trimmed();
    const auto parts = line.split(' ');
    if (parts.size() < 3) continue;
    out.push_back({parts[0].toDouble(), parts[1].toDouble(), line.section(' ', 2)});
  }
  return out;
}

}  // namespace rb::hw::test
