#pragma once
// Message times are int64 microseconds (utime); algorithms think in seconds. One conversion
// each way, so a factor is never typed by hand.
#include <cstdint>

namespace slamnav {

constexpr double to_seconds(int64_t microseconds) {
  return static_cast<double>(microseconds) * 1e-6;
}

// Truncates towards zero, as a cast does: durations from configs are whole microseconds.
constexpr int64_t to_microseconds(double seconds) {
  return static_cast<int64_t>(seconds * 1e6);
}

}  // namespace slamnav
