#pragma once
// Differential-drive dead reckoning, the one integration the base, the simulator, the log
// readers and the landmark motion model share.
#include "slamnav/common/pose2.hpp"

namespace slamnav {

// The pose after the left and right wheels travelled `left` and `right` metres from `pose`:
// the mean distance along the midpoint heading (exact for an arc to second order).
Pose2 drive_wheels(const Pose2& pose, double left, double right, double wheelbase);

}  // namespace slamnav
