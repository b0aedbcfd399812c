#pragma once
// The one monotonic host clock every frame is stamped on (steady_clock, seconds).
#include <chrono>

namespace rb::hw {

inline double hostNow_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// Time a frame of `bytes` takes on a serial line at `baud` (8N1: 10 bits a byte); its first byte
// left the device this long before the last one arrived.
inline double transportLatency_s(std::size_t bytes, int baud) {
  return baud > 0 ? static_cast<double>(bytes) * 10.0 / baud : 0.0;
}

}  // namespace rb::hw
