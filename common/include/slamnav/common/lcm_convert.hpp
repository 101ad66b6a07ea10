#pragma once
// Conversions between the algorithms' plain structs and the LCM messages: the one place
// where a service's main turns one into the other.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "slamnav/common/depth_image.hpp"
#include "slamnav/common/diff_drive.hpp"
#include "slamnav/common/laser_scan.hpp"
#include "slamnav/common/pose2.hpp"
#include "slamnav/depth_image_t.hpp"
#include "slamnav/laser_scan_t.hpp"
#include "slamnav/navigation_command_t.hpp"
#include "slamnav/path_t.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"

namespace slamnav {

laser_scan_t to_message(const LaserScan& scan);
// Throws std::invalid_argument when the message's arrays disagree with nsamples.
LaserScan from_message(const laser_scan_t& msg);

// Field by field; whether the frame can be used is the consumer's to check.
DepthImage from_message(const depth_image_t& msg);
depth_image_t to_message(const DepthImage& image);

wheel_odometry_t to_message(const WheelOdometry& odometry);
WheelOdometry from_message(const wheel_odometry_t& msg);

// What a localisation publishes (the mapper, the landmark service).
struct PoseEstimate {
  int64_t utime = 0;
  Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // over (x, y, theta)
  std::string source;
  int8_t status = pose_estimate_t::STATUS_OK;
  float match_quality = 0.0f;
};

// The heading is wrapped to [-pi, pi), as the message says.
pose_estimate_t to_message(const PoseEstimate& estimate);
PoseEstimate from_message(const pose_estimate_t& msg);

// The waypoints of a path and of a FOLLOW command; the unpackers throw
// std::invalid_argument when the arrays disagree with the count.
void set_points(path_t& msg, const std::vector<Eigen::Vector2d>& points);
std::vector<Eigen::Vector2d> points_of(const path_t& msg);
void set_waypoints(navigation_command_t& msg, const std::vector<Eigen::Vector2d>& waypoints);
std::vector<Eigen::Vector2d> waypoints_of(const navigation_command_t& msg);

}  // namespace slamnav
