#include "slamnav/common/node_clock.hpp"

#include <algorithm>

#include "slamnav/common/process_stats.hpp"

namespace slamnav {

int64_t NodeClock::now_utime() const {
  int64_t now = 0;
  if (simulated_ && speed_ <= 0.0) {
    now = sim_utime_;
  } else if (simulated_) {
    const auto elapsed =
        static_cast<int64_t>(static_cast<double>(monotonic_us() - received_monotonic_us_) * speed_);
    now = sim_utime_ + std::clamp<int64_t>(elapsed, 0, kMaxExtrapolationUs);
  } else {
    now = wall_utime();
  }
  last_returned_ = std::max(last_returned_, now);
  return last_returned_;
}

void NodeClock::on_sim_clock(int64_t sim_utime, double speed) {
  if (!simulated_) last_returned_ = 0;  // leaving wall time: the sim epoch starts near zero
  simulated_ = true;
  sim_utime_ = sim_utime;
  speed_ = speed > 0.0 ? speed : 0.0;
  received_monotonic_us_ = monotonic_us();
}

int64_t NodeClock::wall_us_until(int64_t utime) const {
  const int64_t remaining = utime - now_utime();
  if (remaining <= 0) return 0;
  if (simulated_ && speed_ <= 0.0) return kPausedWaitUs;
  return static_cast<int64_t>(static_cast<double>(remaining) / speed());
}

}  // namespace slamnav
