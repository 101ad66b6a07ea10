#include "odometry.hpp"

#include <cmath>
#include <stdexcept>

#include "slamnav/common/diff_drive.hpp"

namespace slamnav::base {

DiffDriveOdometry::DiffDriveOdometry(double wheelbase_m) : wheelbase_(wheelbase_m) {
  if (!(wheelbase_m > 0.0)) throw std::invalid_argument("wheelbase must be > 0");
}

void DiffDriveOdometry::continue_from(double left_m, double right_m) {
  left_origin_ = left_m - state_.left_distance;
  right_origin_ = right_m - state_.right_distance;
  initialised_ = true;
}

void DiffDriveOdometry::update(double left_m, double right_m, double left_mps, double right_mps,
                               int64_t utime) {
  if (!initialised_) {
    left_origin_ = left_m;
    right_origin_ = right_m;
    initialised_ = true;
  }
  const double left = left_m - left_origin_;
  const double right = right_m - right_origin_;
  state_.pose = drive_wheels(state_.pose, left - state_.left_distance,
                             right - state_.right_distance, wheelbase_);
  state_.left_distance = left;
  state_.right_distance = right;
  state_.left_velocity = left_mps;
  state_.right_velocity = right_mps;
  state_.v = (left_mps + right_mps) / 2.0;
  state_.omega = (right_mps - left_mps) / wheelbase_;
  state_.utime = utime;
}

}  // namespace slamnav::base
