#pragma once
// How fast simulated time runs. It follows the wall clock times the speed, with two limits that
// keep a busy machine from breaking the run (docs/deploy.md, "A busy machine"):
//  - No catching up: one call advances at most max_step of simulated time. A simulator that was
//    not scheduled for 50 ms would otherwise emit 0.5 s (at 10x) of LIDAR bytes and encoder
//    motion in one burst that the drivers stamp with a single time.
//  - A bound on scheduling lag (max_lag > 0): a process that waits W of wall time for a CPU
//    stamps what it reads W x speed late in simulated time (a LIDAR revolution against the wheel
//    odometry). The speed is lowered so that the longest recent wait between two of this
//    process's own turns, times the speed, stays within max_lag.
//  - Lockstep with the stack (max_lead > 0): simulated time waits while it is more than max_lead
//    ahead of the newest time the stack reported (the mapper's pose), as Gazebo's and PX4 SITL's
//    lockstep do. A machine too slow for the speed then runs the same simulation slower. A
//    stack silent for max_hold of wall time is not waited for (it may have stopped).
#include <cstdint>

namespace slamnav::sim {

struct PaceConfig {
  double speed = 1.0;                 // simulated seconds per wall second (> 0)
  int64_t max_step_us = 50'000;       // simulated us per call at most
  int64_t max_lead_us = 0;            // simulated us ahead of the stack; 0 = no lockstep
  int64_t max_lag_us = 0;             // simulated us a scheduling wait may span; 0 = no bound
  int64_t lag_memory_us = 2'000'000;  // wall us over which the longest wait fades
  int64_t max_hold_wall_us = 2'000'000;
};

class SimPace {
 public:
  explicit SimPace(const PaceConfig& config);

  // The simulated time to advance to from `sim_us` at monotonic wall time `wall_us`.
  int64_t target(int64_t wall_us, int64_t sim_us);
  // The stack reached simulated time `sim_us` (a pose estimate's utime, simulation clock).
  void on_stack_time(int64_t sim_us, int64_t wall_us);

  // The last target() was held back for the stack (simulated time stands still).
  bool holding() const { return holding_; }
  // Simulated seconds per wall second now (the speed, or less on a busy machine).
  double speed_now() const { return speed_now_; }
  // Wall time spent waiting for the stack, and simulated time given up to no catching up.
  int64_t held_wall_us() const { return held_wall_us_; }
  int64_t dropped_sim_us() const { return dropped_sim_us_; }
  // The stack went silent for max_hold while being waited for (counted once per silence).
  int silences() const { return silences_; }

 private:
  double bounded_speed(int64_t wall_step);

  PaceConfig config_;
  int64_t last_wall_us_ = -1;
  double carry_us_ = 0.0;
  double longest_wait_us_ = 0.0;  // between two calls, fading over lag_memory
  double speed_now_ = 1.0;        // the fraction of a microsecond not yet advanced
  int64_t stack_sim_us_ = -1, stack_wall_us_ = 0;
  int64_t held_wall_us_ = 0, dropped_sim_us_ = 0;
  int silences_ = 0;
  bool silent_ = false;
  bool holding_ = false;
};

}  // namespace slamnav::sim
