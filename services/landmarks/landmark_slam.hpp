#pragma once
// Landmark SLAM filters behind one interface: FastSLAM 1.0 and 2.0 (Montemerlo et al. 2002,
// 2003) and the thesis's SimpleSLAM (3.4.1). Odometry in, observation sets in, a pose and a
// landmark map out. Time comes from the inputs.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "landmark_config.hpp"
#include "landmark_types.hpp"
#include "slamnav/common/pose2.hpp"

namespace slamnav::landmarks {

struct Estimate {
  Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 1e-4;
  std::vector<int> associations;  // landmark id per observation (-1 = none)
};

class LandmarkSlam {
 public:
  virtual ~LandmarkSlam() = default;
  // Odometry poses in the odometry frame; the filter uses their increments.
  void on_odometry(const Pose2& odometry_pose);
  // One set of observations taken at the latest odometry pose.
  virtual Estimate update(const std::vector<Observation>& observations) = 0;
  virtual std::vector<Landmark> landmarks() const = 0;

 protected:
  // The odometry increment since the last update (identity when none), consumed.
  Pose2 take_increment();

 private:
  std::optional<Pose2> last_used_, latest_;
};

// Throws std::invalid_argument for an unknown method.
std::unique_ptr<LandmarkSlam> make_landmark_slam(const FilterConfig& config);

// Observation model: range and bearing of `landmark` from `pose`, and the Jacobians with
// respect to the landmark (2 x 2) and the pose (2 x 3).
struct Predicted {
  Eigen::Vector2d z;
  Eigen::Matrix2d h_landmark;
  Eigen::Matrix<double, 2, 3> h_pose;
};
Predicted predict_observation(const Pose2& pose, const Eigen::Vector2d& landmark);
Eigen::Vector2d innovation(const Observation& o, const Eigen::Vector2d& predicted);
// Where an observation puts its landmark, seen from `pose`.
Eigen::Vector2d landmark_position(const Pose2& pose, const Observation& o);

// The thesis's motion model (3.1.1): the increment split into wheel distances, each with
// N(0, sigma_base + sigma_per_m * |d|), joined again.
class MotionModel {
 public:
  explicit MotionModel(const MotionNoise& noise) : noise_(noise) {}
  Pose2 sample(const Pose2& pose, const Pose2& increment, std::mt19937& rng) const;
  // The increment's covariance over (x, y, theta) in the frame of `pose` (for FastSLAM 2).
  Eigen::Matrix3d covariance(const Pose2& pose, const Pose2& increment) const;

 private:
  MotionNoise noise_;
};

}  // namespace slamnav::landmarks
