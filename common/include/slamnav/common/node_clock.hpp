#pragma once
// "Now" for a process: the simulator's clock when one is being published, else the wall clock.
// Everything that stamps messages or polls at a rate asks this clock, so a simulation run at
// --speed 10 looks to every process exactly like one at 1x.
#include <cstdint>

namespace slamnav {

class NodeClock {
 public:
  // Time in microseconds since the UNIX epoch (wall) or since the simulation's epoch.
  int64_t now_utime() const;

  // Feed a sim_clock_t. From then on the clock follows the simulation, extrapolating between
  // ticks at `speed` but never more than kMaxExtrapolationUs past the last tick (a stalled
  // simulator must not see time run on). Speed 0: the simulation is paused (held for the
  // stack, or running unpaced): the clock stays at the tick's time.
  void on_sim_clock(int64_t sim_utime, double speed);

  bool simulated() const { return simulated_; }
  double speed() const { return simulated_ ? speed_ : 1.0; }

  // Wall-clock microseconds until now_utime() reaches `utime` (0 when already past).
  int64_t wall_us_until(int64_t utime) const;

  static constexpr int64_t kMaxExtrapolationUs = 100000;
  // Wall time to wait for a timer while the simulation is paused (a tick ends the wait anyway).
  static constexpr int64_t kPausedWaitUs = 10000;

 private:
  bool simulated_ = false;
  int64_t sim_utime_ = 0;
  int64_t received_monotonic_us_ = 0;
  double speed_ = 1.0;
  mutable int64_t last_returned_ = 0;  // now_utime() never goes backwards
};

}  // namespace slamnav
