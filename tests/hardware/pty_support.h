#pragma once
// Helpers of the pseudo-terminal tests: programs, waiting, sequence checks.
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
    if (std::equal(received.begin(), received.end(), sent.begin() + static_cast<long>(k))) return true;
  return false;
}

}  // namespace rb::hw::test
