#include "visual_odometry.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/rgbd.hpp>

#include "slamnav/common/time_units.hpp"

namespace slamnav::odometry {

namespace {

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
  cv::cv2eigen(rt, m);
  return Eigen::Isometry3d(m);
}

// The robot's planar motion as ICP's transform: the keyframe's optical points in the frame's.
cv::Mat optical_rt(const Pose2& motion, const Eigen::Isometry3d& mount) {
  Eigen::Isometry3d robot = Eigen::Isometry3d::Identity();
  robot.translation() = Eigen::Vector3d(motion.x, motion.y, 0.0);
  robot.linear() = Eigen::AngleAxisd(motion.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix4d m = (mount.inverse() * robot * mount).inverse().matrix();
  cv::Mat rt;
  cv::eigen2cv(m, rt);
  return rt;
}

// A point or normal of OpenCV's frame cache (3 or 4 floats a pixel, NaN where none).
std::optional<Eigen::Vector3d> vector_at(const cv::Mat& m, int u, int v) {
  const auto* p = m.ptr<float>(v) + static_cast<ptrdiff_t>(u) * m.channels();
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return std::nullopt;
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

// How the keyframe's surfaces fix the match: each keyframe point with a normal, moved by
// `keyframe_to_frame` (ICP's result, optical frames) and projected into the frame, is an inlier
// where it lands within 3 sigmas of the frame's depth (`depth` in metres, NaN where none;
// sigma = residual_sigma times the depth's square beyond 1 m: the noise of a depth camera, and
// so of its normals, grows with it). For an inlier p with normal n in the robot's frame, a
// planar motion (dx, dy, dtheta) moves its point-to-plane residual by
// J = [n_x, n_y, p_x n_y - p_y n_x]; H = the sum of J^T J / (sigma / residual_sigma)^2 over the
// inliers, divided by all the keyframe's points. Only what both frames see counts: a wall at
// the keyframe's edge that the turn took out of view fixes nothing.
struct MatchFit {
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();  // H, per keyframe point
  long points = 0;                                        // the keyframe's, with normals
  long inliers = 0;
};

MatchFit match_fit(const cv::rgbd::OdometryFrame& keyframe, const cv::Mat& depth,
                   const DepthImage& frame, const Eigen::Isometry3d& keyframe_to_frame,
                   const Eigen::Isometry3d& mount, double residual_sigma) {
  const cv::Mat& cloud = keyframe.pyramidCloud[0];
  const cv::Mat& normals = keyframe.pyramidNormals[0];
  MatchFit fit;
  for (int v = 0; v < cloud.rows; ++v) {
    for (int u = 0; u < cloud.cols; ++u) {
      const auto point = vector_at(cloud, u, v);
      const auto normal = vector_at(normals, u, v);
      if (!point || !normal) continue;
      ++fit.points;
      const Eigen::Vector3d& optical = *point;

      const Eigen::Vector3d q = keyframe_to_frame * optical;
      if (q.z() <= 0.0) continue;
      const auto pu = static_cast<int>(std::lround(frame.fx * q.x() / q.z() + frame.cx));
      const auto pv = static_cast<int>(std::lround(frame.fy * q.y() / q.z() + frame.cy));
      if (pu < 0 || pv < 0 || pu >= depth.cols || pv >= depth.rows) continue;
      const float z = depth.at<float>(pv, pu);
      const double noise = std::max(1.0, optical.z() * optical.z());
      if (!std::isfinite(z) || std::abs(z - q.z()) > 3.0 * residual_sigma * noise) continue;
      ++fit.inliers;
      const Eigen::Vector3d p = mount * optical;
      const Eigen::Vector3d n = mount.linear() * *normal;
      const Eigen::Vector3d j(n.x(), n.y(), p.x() * n.y() - p.y() * n.x());
      fit.information += j * j.transpose() / (noise * noise);
    }
  }
  if (fit.points > 0) fit.information /= static_cast<double>(fit.points);
  return fit;
}

// The frame's information N_eff H / sigma^2 along the directions its surfaces fix (an
// eigenvalue of H of at least min_information), nothing along the others, and the motion limits
// over the frames since the keyframe as a prior (what ICP would accept anywhere), inverted: a
// direction the frame does not see comes out as uncertain as the limits allow.
Eigen::Matrix3d covariance_from(const Eigen::Matrix3d& information, long points, int frames,
                                const VisualOdometryConfig& c) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(information);
  const double n = static_cast<double>(std::min<long>(points, c.independent_points));
  Eigen::Vector3d seen = eig.eigenvalues();
  for (int i = 0; i < 3; ++i)
    seen(i) =
        seen(i) >= c.min_information ? n * seen(i) / (c.residual_sigma * c.residual_sigma) : 0.0;
  Eigen::Matrix3d total = eig.eigenvectors() * seen.asDiagonal() * eig.eigenvectors().transpose();
  const double reach = c.max_translation * frames, turn = c.max_rotation * frames;
  total(0, 0) += 1.0 / (reach * reach);
  total(1, 1) += 1.0 / (reach * reach);
  total(2, 2) += 1.0 / (turn * turn);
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
  cv::Ptr<cv::rgbd::Odometry> icp;
  cv::Ptr<cv::rgbd::OdometryFrame> keyframe;
  DepthImage keyframe_header;  // its size, intrinsics, mount and time (no depths)
  int64_t last_utime = 0;      // of the last frame
  cv::Mat last_rt;             // the last frame's ICP result against the keyframe
  Pose2 last_motion;           // and the robot's motion it meant
  int frames_since_keyframe = 0;

  void make_keyframe(const cv::Ptr<cv::rgbd::OdometryFrame>& frame, const DepthImage& header) {
    keyframe = frame;
    keyframe_header = header;
    keyframe_header.depth_mm.clear();
    last_rt = cv::Mat();
    last_motion = Pose2();
    frames_since_keyframe = 0;
  }

  // The frame against the keyframe: the robot's motion since it with its covariance, or none
  // when the match is refused (counted by why).
  std::optional<VisualIncrement> match(const DepthImage& frame, const cv::Mat& depth,
                                       const cv::Ptr<cv::rgbd::OdometryFrame>& current,
                                       const VisualOdometryConfig& c, VisualOdometryCounts& counts);
};

std::optional<VisualIncrement> VisualOdometry::Impl::match(
    const DepthImage& frame, const cv::Mat& depth, const cv::Ptr<cv::rgbd::OdometryFrame>& current,
    const VisualOdometryConfig& c, VisualOdometryCounts& counts) {
  ++frames_since_keyframe;
  cv::Mat rt;
  cv::Ptr<cv::rgbd::OdometryFrame> dst = current;
  if (!icp->compute(keyframe, dst, rt, last_rt)) {
    ++counts.not_converged;
    return std::nullopt;
  }
  const Eigen::Isometry3d mount = optical_to_robot(frame);
  const Eigen::Isometry3d keyframe_in_frame = to_isometry(rt);
  const PlanarMotion planar = planar_motion(keyframe_in_frame.inverse(), mount);
  if (std::abs(planar.height_change) > c.max_height_change || planar.tilt > c.max_tilt) {
    ++counts.off_plane;
    return std::nullopt;
  }
  const MatchFit fit =
      match_fit(*keyframe, depth, frame, keyframe_in_frame, mount, c.residual_sigma);
  if (fit.inliers < c.min_overlap * fit.points) {
    ++counts.poor_overlap;
    return std::nullopt;
  }
  // ICP slides freely along what the frames do not fix (along a wall it faces): the arc
  // constraint, with the covariance that says which way is free, takes the slide out.
  VisualIncrement out{keyframe_header.utime, frame.utime, planar.motion,
                      covariance_from(fit.information, fit.inliers, frames_since_keyframe, c)};
  if (c.lateral_sigma > 0.0) constrain_to_arc(out.motion, out.covariance, c.lateral_sigma);
  // Along a corridor nothing fixes the distance: its slide is not a wrong match (its variance
  // says so), a jump sideways or in the turn is.
  const Pose2 jump = last_motion.inverse() * out.motion;
  if (std::abs(jump.y) > c.max_translation || std::abs(jump.theta) > c.max_rotation) {
    ++counts.jumps;
    return std::nullopt;
  }
  last_motion = out.motion;
  last_rt = optical_rt(out.motion, mount);
  return out;
}

VisualOdometry::VisualOdometry(const VisualOdometryConfig& config)
    : config_(config), impl_(std::make_unique<Impl>()) {}

VisualOdometry::~VisualOdometry() = default;

namespace {

bool same_camera(const DepthImage& a, const DepthImage& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
         a.cx == b.cx && a.cy == b.cy && a.mount_x == b.mount_x && a.mount_y == b.mount_y &&
         a.mount_z == b.mount_z && a.mount_yaw == b.mount_yaw && a.mount_pitch == b.mount_pitch;
}

cv::Ptr<cv::rgbd::Odometry> make_icp(const DepthImage& f, const VisualOdometryConfig& c) {
  const cv::Mat k = (cv::Mat_<float>(3, 3) << f.fx, 0, f.cx, 0, f.fy, f.cy, 0, 0, 1);
  auto icp = cv::rgbd::ICPOdometry::create(
      k, static_cast<float>(c.min_depth), static_cast<float>(c.max_depth),
      static_cast<float>(c.max_depth_diff), static_cast<float>(c.points_part));
  // Its own limits are checked on the planar motion below, after the arc constraint.
  icp->setMaxTranslation(1e3);
  icp->setMaxRotation(180.0);
  return icp;
}

}  // namespace

VisualStep VisualOdometry::add(const DepthImage& frame) {
  ++counts_.frames;
  cv::Mat depth, mask;
  depth_in_metres(frame, config_, depth, mask);
  auto current = cv::rgbd::OdometryFrame::create(cv::Mat(), depth, mask);
  Impl& s = *impl_;
  const bool continues = s.keyframe && same_camera(frame, s.keyframe_header) &&
                         frame.utime > s.last_utime &&
                         to_seconds(frame.utime - s.last_utime) <= config_.max_gap;
  if (s.keyframe && !continues) ++counts_.restarts;
  if (!continues) s.icp = make_icp(frame, config_);
  s.icp->prepareFrameCache(current, cv::rgbd::OdometryFrame::CACHE_ALL);
  s.last_utime = frame.utime;
  const auto increment =
      continues ? s.match(frame, depth, current, config_, counts_) : std::nullopt;
  const bool far_enough =
      increment && (increment->motion.translation().norm() >= config_.keyframe_distance ||
                    std::abs(increment->motion.theta) >= config_.keyframe_turn ||
                    to_seconds(frame.utime - increment->from_utime) >= config_.keyframe_period);
  if (increment && !far_enough) return VisualStep{increment->from_utime, std::nullopt};
  s.make_keyframe(current, frame);
  if (increment) ++counts_.increments;
  return VisualStep{frame.utime, increment};
}

}  // namespace slamnav::odometry
