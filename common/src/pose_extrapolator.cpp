#include "slamnav/common/pose_extrapolator.hpp"

namespace slamnav {

void PoseExtrapolator::add_odometry(int64_t utime, const Pose2& odometry_pose) {
  if (const auto newest = odometry_.newest(); newest && utime < newest->first) {
    map_from_odom_.reset();
    estimate_utime_.reset();  // it was placed in the old odometry frame
  }
  odometry_.push(utime, odometry_pose);
  // An estimate that came before any odometry is anchored at the first reading.
  if (!map_from_odom_ && estimate_utime_) anchor();
}

void PoseExtrapolator::add_estimate(int64_t utime, const Pose2& map_pose) {
  estimate_utime_ = utime;
  estimate_ = map_pose;
  if (!odometry_.empty()) anchor();
}

void PoseExtrapolator::anchor() {
  map_from_odom_ = estimate_ * odometry_.at(*estimate_utime_)->inverse();
}

std::optional<Pose2> PoseExtrapolator::now() const {
  const auto newest = odometry_.newest();
  if (!map_from_odom_ || !newest) return std::nullopt;
  return *map_from_odom_ * newest->second;
}

std::optional<int64_t> PoseExtrapolator::newest_odometry_utime() const {
  const auto newest = odometry_.newest();
  return newest ? std::optional<int64_t>(newest->first) : std::nullopt;
}

}  // namespace slamnav
