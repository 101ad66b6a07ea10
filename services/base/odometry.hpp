#pragma once
// Differential-drive odometry from cumulative wheel distances (thesis eq. 2.1-2.4):
//   dtheta = (dR - dL) / wheelbase,  D = (dR + dL) / 2,
//   dx = D cos(theta_mid), dy = D sin(theta_mid), theta_mid = theta + dtheta / 2.
#include <cstdint>

#include "slamnav/common/diff_drive.hpp"
#include "slamnav/common/pose2.hpp"

namespace slamnav::base {

class DiffDriveOdometry {
 public:
  explicit DiffDriveOdometry(double wheelbase_m);

  // Cumulative wheel travel (m) and wheel speeds (m/s) at `utime`. The first call sets the
  // origin; later calls integrate the increments.
  void update(double left_m, double right_m, double left_mps, double right_mps, int64_t utime);
  // The encoders restarted (a reconnect, a power cycle): take these readings as the current
  // cumulative distances, so the pose and distances carry on without a jump.
  void continue_from(double left_m, double right_m);
  const WheelOdometry& state() const { return state_; }
  bool initialised() const { return initialised_; }

 private:
  double wheelbase_;
  bool initialised_ = false;
  double left_origin_ = 0.0;
  double right_origin_ = 0.0;
  WheelOdometry state_;
};

// Encoder readings that no wheel could produce. A reply taken for another's (a late answer to a
// timed-out request: the ODrive ASCII protocol has no request ids, and "f 1" answered with axis
// 0's counts swaps the wheels) shows as a wheel faster than max_speed since the last reading
// taken: rejected. A jump that stays, `persist` readings in a row, is the encoders having
// restarted: accepted, and the caller continues odometry from the new counts.
class WheelJumpFilter {
 public:
  enum class Verdict { kTaken, kRejected, kRestarted };
  WheelJumpFilter(double max_speed_mps, int persist = 3)
      : max_speed_(max_speed_mps), persist_(persist) {}
  Verdict check(double left_m, double right_m, int64_t utime);
  // The next reading is taken as it is (after a reconnect).
  void reset() { has_last_ = false; }
  uint64_t rejected() const { return rejected_; }

 private:
  double max_speed_;
  int persist_;
  bool has_last_ = false;
  double last_left_ = 0.0, last_right_ = 0.0;
  int64_t last_utime_ = 0;
  int in_a_row_ = 0;
  uint64_t rejected_ = 0;
};

}  // namespace slamnav::base
