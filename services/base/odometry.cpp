#include "odometry.hpp"

#include <algorithm>

#include <cmath>
#include <stdexcept>

#include "slamnav/common/diff_drive.hpp"
#include "slamnav/common/time_units.hpp"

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

WheelJumpFilter::Verdict WheelJumpFilter::check(double left_m, double right_m, int64_t utime) {
  const auto take = [&](Verdict v) {
    has_last_ = true;
    last_left_ = left_m;
    last_right_ = right_m;
    last_utime_ = utime;
    in_a_row_ = 0;
    return v;
  };
  if (!has_last_) return take(Verdict::kTaken);
  const double dt = std::max(0.0, to_seconds(utime - last_utime_));
  const double reach = max_speed_ * dt + 0.05;  // + encoder quantisation and stamp jitter
  if (std::abs(left_m - last_left_) <= reach && std::abs(right_m - last_right_) <= reach)
    return take(Verdict::kTaken);
  ++rejected_;
  if (++in_a_row_ < persist_) return Verdict::kRejected;
  return take(Verdict::kRestarted);
}

}  // namespace slamnav::base
