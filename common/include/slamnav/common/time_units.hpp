#pragma once
// Message times are int64 microseconds (utime); algorithms think in seconds. One conversion
// each way, so a factor is never typed by hand.
#include <cmath>
#include <cstdint>

namespace slamnav {

constexpr double to_seconds(int64_t microseconds) {
  return static_cast<double>(microseconds) * 1e-6;
}

// To the nearest microsecond: 0.29 s is 290000 us, though 0.29 * 1e6 lies just below it.
inline int64_t to_microseconds(double seconds) {
  return std::llround(seconds * 1e6);
}

}  // namespace slamnav
