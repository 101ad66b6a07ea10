#pragma once
// Differential-drive dead reckoning, the one integration the base, the simulator, the log
// readers and the landmark motion model share.
#include <cstdint>

#include "slamnav/common/pose2.hpp"

namespace slamnav {

// Odometry from wheel encoders at one time: what the base publishes (wheel_odometry_t).
struct WheelOdometry {
  int64_t utime = 0;
  double left_distance = 0.0;  // m since start
  double right_distance = 0.0;
  double left_velocity = 0.0;  // m/s
  double right_velocity = 0.0;
  Pose2 pose;
  double v = 0.0;
  double omega = 0.0;
};

// The pose after the left and right wheels travelled `left` and `right` metres from `pose`:
// the mean distance along the midpoint heading (exact for an arc to second order).
Pose2 drive_wheels(const Pose2& pose, double left, double right, double wheelbase);

}  // namespace slamnav
