#include "visual_odometry.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/rgbd.hpp>

#include "slamnav/common/time_units.hpp"

namespace slamnav::odometry {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Depth in metres as ICP takes it, NaN where there is no return or it is out of range, and
// the mask of the pixels it may use.
void depth_in_metres(const DepthImage& f, const VisualOdometryConfig& c, cv::Mat& depth,
                     cv::Mat& mask) {
  depth.create(f.height, f.width, CV_32FC1);
  mask.create(f.height, f.width, CV_8UC1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const double z = f.at(u, v) / 1000.0;
      const bool use = z >= c.min_depth && z <= c.max_depth;
      depth.at<float>(v, u) = use ? static_cast<float>(z) : nan;
      mask.at<uint8_t>(v, u) = use ? 255 : 0;
    }
  }
}

Eigen::Isometry3d to_isometry(const cv::Mat& rt) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = rt.at<double>(r, c);
  return Eigen::Isometry3d(m);
}

bool finite(const cv::Vec3f& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// The planar information per point of the frame's surfaces, over (x, y, theta): for a point p
// with normal n in the robot's frame, a planar motion (dx, dy, dtheta) moves its point-to-plane
// residual by J = [n_x, n_y, p_x n_y - p_y n_x]; H = mean of J^T J / (its noise relative to
// residual_sigma)^2.
Eigen::Matrix3d planar_information(const cv::Mat& cloud, const cv::Mat& normals,
                                   const cv::Mat& mask, const Eigen::Isometry3d& mount,
                                   long& points) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  points = 0;
  for (int v = 0; v < cloud.rows; ++v) {
    for (int u = 0; u < cloud.cols; ++u) {
      if (!mask.at<uint8_t>(v, u)) continue;
      const cv::Vec3f& pc = cloud.at<cv::Vec3f>(v, u);
      const cv::Vec3f& nc = normals.at<cv::Vec3f>(v, u);
      if (!finite(pc) || !finite(nc)) continue;
      const Eigen::Vector3d p = mount * Eigen::Vector3d(pc[0], pc[1], pc[2]);
      const Eigen::Vector3d n = mount.linear() * Eigen::Vector3d(nc[0], nc[1], nc[2]);
      const Eigen::Vector3d j(n.x(), n.y(), p.x() * n.y() - p.y() * n.x());
      // A depth camera's noise, and so its normals' and residuals', grows with the square of
      // the depth: a point at 2 m says a sixteenth of what one at 1 m or nearer does.
      const double z2 = std::max(1.0, static_cast<double>(pc[2]) * pc[2]);
      h += j * j.transpose() / (z2 * z2);
      ++points;
    }
  }
  return points > 0 ? Eigen::Matrix3d(h / static_cast<double>(points)) : h;
}

// The frame's information N_eff H / sigma^2 along the directions its surfaces fix (an
// eigenvalue of H of at least min_information), nothing along the others, and the motion limits
// as a prior (what ICP would accept anywhere), inverted: a direction the frame does not see
// comes out as uncertain as the limits allow.
Eigen::Matrix3d covariance_from(const Eigen::Matrix3d& information, long points,
                                const VisualOdometryConfig& c) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(information);
  const double n = static_cast<double>(std::min<long>(points, c.independent_points));
  Eigen::Vector3d seen = eig.eigenvalues();
  for (int i = 0; i < 3; ++i)
    seen(i) =
        seen(i) >= c.min_information ? n * seen(i) / (c.residual_sigma * c.residual_sigma) : 0.0;
  Eigen::Matrix3d total = eig.eigenvectors() * seen.asDiagonal() * eig.eigenvectors().transpose();
  total(0, 0) += 1.0 / (c.max_translation * c.max_translation);
  total(1, 1) += 1.0 / (c.max_translation * c.max_translation);
  total(2, 2) += 1.0 / (c.max_rotation * c.max_rotation);
  return total.inverse();
}

// The estimate conditioned on the arc constraint lateral - forward * tan(turn / 2) = 0 (noise
// lateral_sigma), linearised at the estimate: one Kalman update.
void constrain_to_arc(Pose2& motion, Eigen::Matrix3d& covariance, double lateral_sigma) {
  const double half = 0.5 * motion.theta;
  const double residual = motion.y - motion.x * std::tan(half);
  const Eigen::RowVector3d h(-std::tan(half), 1.0,
                             -0.5 * motion.x / (std::cos(half) * std::cos(half)));
  const double s = h * covariance * h.transpose() + lateral_sigma * lateral_sigma;
  const Eigen::Vector3d k = covariance * h.transpose() / s;
  const Eigen::Vector3d corrected =
      Eigen::Vector3d(motion.x, motion.y, motion.theta) - k * residual;
  motion = Pose2(corrected.x(), corrected.y(), corrected.z());
  covariance = (Eigen::Matrix3d::Identity() - k * h) * covariance;
  covariance = 0.5 * (covariance + covariance.transpose());
}

}  // namespace

PlanarMotion planar_motion(const Eigen::Isometry3d& optical_motion,
                           const Eigen::Isometry3d& mount) {
  const Eigen::Isometry3d robot = mount * optical_motion * mount.inverse();
  const Eigen::Matrix3d& r = robot.linear();
  PlanarMotion out;
  out.motion =
      Pose2(robot.translation().x(), robot.translation().y(), std::atan2(r(1, 0), r(0, 0)));
  out.height_change = robot.translation().z();
  out.tilt = std::acos(std::clamp(r(2, 2), -1.0, 1.0));
  return out;
}

struct VisualOdometry::Impl {
  cv::Ptr<cv::rgbd::ICPOdometry> icp;
  cv::Ptr<cv::rgbd::OdometryFrame> previous;
  DepthImage previous_header;  // its size, intrinsics, mount and time (no depths)
};

VisualOdometry::VisualOdometry(const VisualOdometryConfig& config)
    : config_(config), impl_(std::make_unique<Impl>()) {}

VisualOdometry::~VisualOdometry() = default;

namespace {

bool same_camera(const DepthImage& a, const DepthImage& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
         a.cx == b.cx && a.cy == b.cy && a.mount_x == b.mount_x && a.mount_y == b.mount_y &&
         a.mount_z == b.mount_z && a.mount_yaw == b.mount_yaw && a.mount_pitch == b.mount_pitch;
}

cv::Ptr<cv::rgbd::ICPOdometry> make_icp(const DepthImage& f, const VisualOdometryConfig& c) {
  const cv::Mat k = (cv::Mat_<float>(3, 3) << f.fx, 0, f.cx, 0, f.fy, f.cy, 0, 0, 1);
  auto icp = cv::rgbd::ICPOdometry::create(
      k, static_cast<float>(c.min_depth), static_cast<float>(c.max_depth),
      static_cast<float>(c.max_depth_diff), static_cast<float>(c.points_part));
  icp->setMaxTranslation(c.max_translation);
  icp->setMaxRotation(c.max_rotation * 180.0 / kPi);  // OpenCV's is in degrees
  return icp;
}

}  // namespace

std::optional<VisualIncrement> VisualOdometry::add(const DepthImage& frame) {
  ++counts_.frames;
  cv::Mat depth, mask;
  depth_in_metres(frame, config_, depth, mask);
  auto current = cv::rgbd::OdometryFrame::create(cv::Mat(), depth, mask);
  Impl& s = *impl_;
  const bool continues = s.previous && same_camera(frame, s.previous_header) &&
                         frame.utime > s.previous_header.utime &&
                         to_seconds(frame.utime - s.previous_header.utime) <= config_.max_gap;
  if (s.previous && !continues) ++counts_.restarts;
  if (!continues) s.icp = make_icp(frame, config_);
  s.icp->prepareFrameCache(current, cv::rgbd::OdometryFrame::CACHE_ALL);
  std::optional<VisualIncrement> out;
  if (continues) {
    cv::Mat rt;
    if (!s.icp->compute(s.previous, current, rt)) {
      ++counts_.not_converged;
    } else {
      const Eigen::Isometry3d mount = optical_to_robot(frame);
      const PlanarMotion planar = planar_motion(to_isometry(rt).inverse(), mount);
      if (std::abs(planar.height_change) > config_.max_height_change ||
          planar.tilt > config_.max_tilt) {
        ++counts_.off_plane;
      } else {
        long points = 0;
        const Eigen::Matrix3d information =
            planar_information(s.previous->pyramidCloud[0], s.previous->pyramidNormals[0],
                               s.previous->pyramidNormalsMask[0], mount, points);
        Pose2 motion = planar.motion;
        Eigen::Matrix3d covariance = covariance_from(information, points, config_);
        if (config_.lateral_sigma > 0.0)
          constrain_to_arc(motion, covariance, config_.lateral_sigma);
        out = VisualIncrement{s.previous_header.utime, frame.utime, motion, covariance};
        ++counts_.increments;
      }
    }
  }
  s.previous = current;
  s.previous_header = frame;
  s.previous_header.depth_mm.clear();
  return out;
}

}  // namespace slamnav::odometry
