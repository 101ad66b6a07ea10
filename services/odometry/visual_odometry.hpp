#pragma once
// Visual odometry from a depth camera: each frame matched to a keyframe by OpenCV's depth ICP
// (cv::rgbd::ICPOdometry: point-to-plane, a 4-level pyramid, KinectFusion's method), started
// from the frame before's result; once the robot moved keyframe_distance or turned
// keyframe_turn from it (or keyframe_period passed), the motion since the keyframe is an
// increment and the frame the next keyframe (a robot standing or creeping then gathers no
// error frame by frame). The 6-DoF camera motion is carried into the robot's frame through the
// camera's mount and reduced to the floor plane (docs/odometry.md, "Visual odometry"). A motion
// that leaves the plane (the robot does not fly or tip), jumps further than the robot can move
// in a frame, or leaves most of the keyframe unmatched is refused: it is a wrong match, and the
// frame starts a new keyframe. How well the surfaces both frames see fix each planar direction
// comes from their normals, so an increment in front of a single wall (which says nothing of
// sliding along it) carries a covariance that says so. No LCM; time from the frames.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "slamnav/common/config.hpp"
#include "slamnav/common/depth_image.hpp"
#include "slamnav/common/pose2.hpp"

namespace slamnav::odometry {

struct VisualOdometryConfig {
  bool enabled = false;
  double min_depth = 0.3;        // m: closer is the camera's blind zone
  double max_depth = 4.0;        // m: the depth's noise grows with its square
  double max_depth_diff = 0.15;  // m between matched points
  double points_part = 0.5;      // fraction of the pixels ICP uses
  // From the frame before's estimate to this frame's (10 Hz), sideways and in the turn: more is
  // not the robot's motion (it is ICP gone into another basin).
  double max_translation = 0.1;  // m: 1 m/s at 10 Hz
  double max_rotation = 0.15;    // rad: 1.5 rad/s
  // The floor-plane check: what the 6-DoF motion may have of height and of tilt.
  double max_height_change = 0.02;  // m
  double max_tilt = 0.02;           // rad
  // The covariance: a point-to-plane residual's sigma at 1 m depth or nearer (growing with the
  // depth's square beyond), and how many of the frame's points count as independent
  // (neighbours' errors are not).
  double residual_sigma = 0.01;  // m
  int independent_points = 1000;
  // A planar direction whose information per point (an eigenvalue of the mean J^T J, m^2/m^2
  // and rad^2 mixed through the points' lever arms) is under this is not seen.
  double min_information = 0.02;
  // A differential drive cannot slide sideways: its motion over an increment is near an arc,
  // lateral = forward * tan(turn / 2), to within this (tyre scrub, a slip, a changing turn). A
  // narrow camera tells a turn from a sideways shift poorly (both move what it sees across the
  // image); the arc does. 0 for a base that can slide (omni wheels): no constraint.
  double lateral_sigma = 0.005;  // m
  double max_gap = 0.5;          // s between frames: a longer one starts again
  double min_overlap = 0.5;      // of the keyframe's points that must fit the frame
  // When the keyframe moves on: what the robot moved, turned, or how long it was.
  double keyframe_distance = 0.1;  // m
  double keyframe_turn = 0.1;      // rad
  double keyframe_period = 1.0;    // s
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("min_depth", min_depth, config::in_range(0.0, 10.0));
    v("max_depth", max_depth, config::in_range(0.2, 30.0));
    v("max_depth_diff", max_depth_diff, config::in_range(0.001, 1.0));
    v("points_part", points_part, config::in_range(0.01, 1.0));
    v("max_translation", max_translation, config::in_range(0.01, 5.0));
    v("max_rotation", max_rotation, config::in_range(0.01, 3.0));
    v("max_height_change", max_height_change, config::in_range(0.001, 1.0));
    v("max_tilt", max_tilt, config::in_range(0.001, 1.0));
    v("residual_sigma", residual_sigma, config::in_range(1e-4, 1.0));
    v("independent_points", independent_points, config::in_range(1, 1000000));
    v("min_information", min_information, config::in_range(0.0, 1.0));
    v("lateral_sigma", lateral_sigma, config::in_range(0.0, 1.0));
    v("max_gap", max_gap, config::in_range(0.01, 60.0));
    v("min_overlap", min_overlap, config::in_range(0.0, 1.0));
    v("keyframe_distance", keyframe_distance, config::in_range(0.0, 5.0));
    v("keyframe_turn", keyframe_turn, config::in_range(0.0, 3.0));
    v("keyframe_period", keyframe_period, config::in_range(0.0, 60.0));
  }
};

// The robot's motion from a keyframe to a later frame, in the robot's frame at the keyframe
// (x forward, y left, theta counter-clockwise), with its covariance over (x, y, theta).
struct VisualIncrement {
  int64_t from_utime = 0;
  int64_t to_utime = 0;
  Pose2 motion;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};

struct VisualOdometryCounts {
  long frames = 0;
  long increments = 0;
  long not_converged = 0;  // ICP found no motion within the limits: the frame is the keyframe
  long off_plane = 0;      // a motion with height or tilt: refused, the frame is the keyframe
  long poor_overlap = 0;   // under min_overlap of the keyframe fits the frame: the same
  long jumps = 0;          // sideways or in the turn beyond the limits from the last frame's
  long restarts = 0;       // a gap, a new size or intrinsics, time going back
};

// What one frame gave: the keyframe's time after it (the frame's own when it became one), and
// the increment from the keyframe before when it ended one.
struct VisualStep {
  int64_t keyframe_utime = 0;
  std::optional<VisualIncrement> increment;
};

class VisualOdometry {
 public:
  explicit VisualOdometry(const VisualOdometryConfig& config);
  ~VisualOdometry();
  VisualOdometry(const VisualOdometry&) = delete;
  VisualOdometry& operator=(const VisualOdometry&) = delete;

  // A frame that passed depth_frame_problem.
  VisualStep add(const DepthImage& frame);
  const VisualOdometryCounts& counts() const { return counts_; }

 private:
  struct Impl;
  VisualOdometryConfig config_;
  VisualOdometryCounts counts_;
  std::unique_ptr<Impl> impl_;
};

// The 6-DoF camera motion `optical_motion` (the second frame's optical pose in the first's)
// as the robot's planar motion through the mount `mount` (optical_to_robot), with the height
// change and tilt it has off the floor plane.
struct PlanarMotion {
  Pose2 motion;
  double height_change = 0.0;  // m
  double tilt = 0.0;           // rad between the robot's up axes before and after
};
PlanarMotion planar_motion(const Eigen::Isometry3d& optical_motion, const Eigen::Isometry3d& mount);

}  // namespace slamnav::odometry
