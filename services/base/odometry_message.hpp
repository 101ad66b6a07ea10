#pragma once
// The base's odometry as the message it publishes (also used by the simulator's direct mode).
#include "odometry.hpp"
#include "slamnav/wheel_odometry_t.hpp"

namespace slamnav::base {

wheel_odometry_t to_message(const OdometryState& state);

}  // namespace slamnav::base
