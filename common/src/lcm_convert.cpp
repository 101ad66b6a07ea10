#include "slamnav/common/lcm_convert.hpp"

#include <stdexcept>

namespace slamnav {

laser_scan_t to_message(const LaserScan& scan) {
  laser_scan_t msg;
  msg.utime = scan.utime;
  msg.sensor = scan.sensor;
  msg.scan_duration = scan.scan_duration;
  msg.range_min = scan.range_min;
  msg.range_max = scan.range_max;
  msg.sensor_x = scan.sensor_pose.x;
  msg.sensor_y = scan.sensor_pose.y;
  msg.sensor_theta = scan.sensor_pose.theta;
  msg.nsamples = static_cast<int32_t>(scan.size());
  msg.ranges = scan.ranges;
  msg.angles = scan.angles;
  msg.quality = scan.quality;
  return msg;
}

LaserScan from_message(const laser_scan_t& msg) {
  const auto n = static_cast<size_t>(msg.nsamples);
  if (msg.nsamples < 0 || msg.ranges.size() != n || msg.angles.size() != n ||
      msg.quality.size() != n) {
    throw std::invalid_argument("laser_scan_t: nsamples " + std::to_string(msg.nsamples) +
                                " disagrees with the arrays");
  }
  LaserScan scan;
  scan.utime = msg.utime;
  scan.sensor = msg.sensor;
  scan.scan_duration = msg.scan_duration;
  scan.range_min = msg.range_min;
  scan.range_max = msg.range_max;
  scan.sensor_pose = {msg.sensor_x, msg.sensor_y, msg.sensor_theta};
  scan.ranges = msg.ranges;
  scan.angles = msg.angles;
  scan.quality = msg.quality;
  return scan;
}

DepthImage from_message(const depth_image_t& msg) {
  DepthImage d;
  d.utime = msg.utime;
  d.camera = msg.camera;
  d.width = msg.width;
  d.height = msg.height;
  d.fx = msg.fx;
  d.fy = msg.fy;
  d.cx = msg.cx;
  d.cy = msg.cy;
  d.mount_x = msg.mount_x;
  d.mount_y = msg.mount_y;
  d.mount_z = msg.mount_z;
  d.mount_yaw = msg.mount_yaw;
  d.mount_pitch = msg.mount_pitch;
  d.depth_mm = msg.depth_mm;
  return d;
}

depth_image_t to_message(const DepthImage& image) {
  depth_image_t m{};
  m.utime = image.utime;
  m.camera = image.camera;
  m.width = image.width;
  m.height = image.height;
  m.fx = image.fx;
  m.fy = image.fy;
  m.cx = image.cx;
  m.cy = image.cy;
  m.mount_x = image.mount_x;
  m.mount_y = image.mount_y;
  m.mount_z = image.mount_z;
  m.mount_yaw = image.mount_yaw;
  m.mount_pitch = image.mount_pitch;
  m.size = static_cast<int32_t>(image.depth_mm.size());
  m.depth_mm = image.depth_mm;
  return m;
}

wheel_odometry_t to_message(const WheelOdometry& odometry) {
  wheel_odometry_t msg{};
  msg.utime = odometry.utime;
  msg.left_distance = odometry.left_distance;
  msg.right_distance = odometry.right_distance;
  msg.left_velocity = odometry.left_velocity;
  msg.right_velocity = odometry.right_velocity;
  msg.x = odometry.pose.x;
  msg.y = odometry.pose.y;
  msg.theta = odometry.pose.theta;
  msg.v = odometry.v;
  msg.omega = odometry.omega;
  return msg;
}

WheelOdometry from_message(const wheel_odometry_t& msg) {
  WheelOdometry odometry;
  odometry.utime = msg.utime;
  odometry.left_distance = msg.left_distance;
  odometry.right_distance = msg.right_distance;
  odometry.left_velocity = msg.left_velocity;
  odometry.right_velocity = msg.right_velocity;
  odometry.pose = {msg.x, msg.y, msg.theta};
  odometry.v = msg.v;
  odometry.omega = msg.omega;
  return odometry;
}

pose_estimate_t to_message(const PoseEstimate& estimate) {
  pose_estimate_t msg{};
  msg.utime = estimate.utime;
  msg.x = estimate.pose.x;
  msg.y = estimate.pose.y;
  msg.theta = wrap_angle(estimate.pose.theta);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) msg.covariance[r * 3 + c] = estimate.covariance(r, c);
  }
  msg.source = estimate.source;
  msg.status = estimate.status;
  msg.match_quality = estimate.match_quality;
  return msg;
}

PoseEstimate from_message(const pose_estimate_t& msg) {
  PoseEstimate estimate;
  estimate.utime = msg.utime;
  estimate.pose = {msg.x, msg.y, msg.theta};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) estimate.covariance(r, c) = msg.covariance[r * 3 + c];
  }
  estimate.source = msg.source;
  estimate.status = msg.status;
  estimate.match_quality = msg.match_quality;
  return estimate;
}

namespace {

void pack(const std::vector<Eigen::Vector2d>& points, std::vector<double>& xs,
          std::vector<double>& ys, int32_t& count) {
  xs.clear();
  ys.clear();
  for (const auto& p : points) {
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  count = static_cast<int32_t>(points.size());
}

std::vector<Eigen::Vector2d> unpack(const std::vector<double>& xs, const std::vector<double>& ys,
                                    int32_t count, const char* what) {
  if (count < 0 || xs.size() != static_cast<size_t>(count) ||
      ys.size() != static_cast<size_t>(count)) {
    throw std::invalid_argument(std::string(what) + ": count " + std::to_string(count) +
                                " disagrees with the arrays");
  }
  std::vector<Eigen::Vector2d> points;
  points.reserve(xs.size());
  for (size_t i = 0; i < xs.size(); ++i) points.emplace_back(xs[i], ys[i]);
  return points;
}

}  // namespace

void set_points(path_t& msg, const std::vector<Eigen::Vector2d>& points) {
  pack(points, msg.x, msg.y, msg.npoints);
}

std::vector<Eigen::Vector2d> points_of(const path_t& msg) {
  return unpack(msg.x, msg.y, msg.npoints, "path_t");
}

void set_waypoints(navigation_command_t& msg, const std::vector<Eigen::Vector2d>& waypoints) {
  pack(waypoints, msg.waypoints_x, msg.waypoints_y, msg.nwaypoints);
}

std::vector<Eigen::Vector2d> waypoints_of(const navigation_command_t& msg) {
  return unpack(msg.waypoints_x, msg.waypoints_y, msg.nwaypoints, "navigation_command_t");
}

}  // namespace slamnav
