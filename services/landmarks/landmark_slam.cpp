#include "landmark_slam.hpp"

#include <cmath>
#include <stdexcept>

#include "fastslam.hpp"
#include "simple_slam.hpp"
#include "slamnav/common/diff_drive.hpp"

namespace slamnav::landmarks {

void LandmarkSlam::on_odometry(const Pose2& odometry_pose) {
  latest_ = odometry_pose;
  if (!last_used_) last_used_ = odometry_pose;
}

Pose2 LandmarkSlam::take_increment() {
  if (!latest_ || !last_used_) return Pose2();
  const Pose2 inc = between(*last_used_, *latest_);
  last_used_ = latest_;
  return inc;
}

std::unique_ptr<LandmarkSlam> make_landmark_slam(const FilterConfig& config) {
  if (config.method == "fastslam1") return std::make_unique<FastSlam>(config, 1);
  if (config.method == "fastslam2") return std::make_unique<FastSlam>(config, 2);
  if (config.method == "simpleslam") return std::make_unique<SimpleSlam>(config);
  throw std::invalid_argument("landmark method '" + config.method +
                              "' is not known (fastslam1, fastslam2, simpleslam)");
}

Predicted predict_observation(const Pose2& pose, const Eigen::Vector2d& landmark) {
  const Eigen::Vector2d d = landmark - pose.translation();
  const double q = std::max(1e-12, d.squaredNorm());
  const double r = std::sqrt(q);
  Predicted p;
  p.z = {r, wrap_angle(std::atan2(d.y(), d.x()) - pose.theta)};
  p.h_landmark << d.x() / r, d.y() / r, -d.y() / q, d.x() / q;
  p.h_pose << -d.x() / r, -d.y() / r, 0.0, d.y() / q, -d.x() / q, -1.0;
  return p;
}

Eigen::Vector2d innovation(const Observation& o, const Eigen::Vector2d& predicted) {
  return {o.range - predicted.x(), wrap_angle(o.bearing - predicted.y())};
}

Eigen::Vector2d landmark_position(const Pose2& pose, const Observation& o) {
  const double a = pose.theta + o.bearing;
  return {pose.x + o.range * std::cos(a), pose.y + o.range * std::sin(a)};
}

namespace {
struct WheelSplit {
  double left, right, distance, dtheta;
};
WheelSplit split(const Pose2& inc, double b) {
  const double d = std::hypot(inc.x, inc.y) * (inc.x < 0.0 ? -1.0 : 1.0);
  const double dtheta = wrap_angle(inc.theta);
  return {d - dtheta * b / 2.0, d + dtheta * b / 2.0, d, dtheta};
}
}  // namespace

Pose2 MotionModel::sample(const Pose2& pose, const Pose2& increment, std::mt19937& rng) const {
  const WheelSplit w = split(increment, noise_.wheelbase);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double left =
      w.left + gauss(rng) * (noise_.sigma_base + noise_.sigma_per_m * std::abs(w.left));
  const double right =
      w.right + gauss(rng) * (noise_.sigma_base + noise_.sigma_per_m * std::abs(w.right));
  const double d = (left + right) / 2.0;
  const double dtheta = (right - left) / noise_.wheelbase;
  // Keep the increment's own direction of travel, scaled to the noisy distance.
  const double scale = std::abs(w.distance) > 1e-9 ? d / w.distance : 0.0;
  const Pose2 noisy = std::abs(w.distance) > 1e-9
                          ? Pose2(increment.x * scale, increment.y * scale, dtheta)
                          : drive_wheels(Pose2(), left, right, noise_.wheelbase);
  return pose * noisy;
}

Eigen::Matrix3d MotionModel::covariance(const Pose2& pose, const Pose2& increment) const {
  const WheelSplit w = split(increment, noise_.wheelbase);
  const double sl = noise_.sigma_base + noise_.sigma_per_m * std::abs(w.left);
  const double sr = noise_.sigma_base + noise_.sigma_per_m * std::abs(w.right);
  const double b = noise_.wheelbase;
  Eigen::Matrix3d local = Eigen::Matrix3d::Zero();
  local(0, 0) = (sl * sl + sr * sr) / 4.0;
  local(1, 1) = 1e-8 + local(0, 0) * 1e-2;  // sideways: only through the heading
  local(2, 2) = (sl * sl + sr * sr) / (b * b);
  local(0, 2) = local(2, 0) = (sr * sr - sl * sl) / (2.0 * b);
  const double heading = pose.theta + w.dtheta / 2.0;
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  rot.topLeftCorner<2, 2>() = Pose2(0, 0, heading).rotation();
  return rot * local * rot.transpose();
}

}  // namespace slamnav::landmarks
