#pragma once
// Waits until a condition that another thread or process makes true holds, bounded in time.
// For state that arrives asynchronously (an emulator acting on bytes in a pty); it checks
// every millisecond and never assumes that a fixed delay is enough.
#include <poll.h>

#include "slamnav/common/process_stats.hpp"

namespace slamnav::testing {

template <class Pred>
bool wait_for(Pred done, double max_seconds) {
  const int64_t deadline = slamnav::monotonic_us() + static_cast<int64_t>(max_seconds * 1e6);
  while (!done()) {
    if (slamnav::monotonic_us() >= deadline) return false;
    ::poll(nullptr, 0, 1);
  }
  return true;
}

}  // namespace slamnav::testing
