#pragma once
#include <Eigen/Core>
#include <vector>

namespace slamnav::landmarks {

// One landmark seen from the robot: range from the robot's origin, bearing counter-clockwise
// in the robot frame, and its noise.
struct Observation {
  double range = 0.0;
  double bearing = 0.0;
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity() * 1e-4;  // (range, bearing)
  int id = -1;  // known identity (a barcode), -1 when unknown
};

struct Landmark {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();  // map frame (m)
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  int id = -1;  // the filter's own number (or the known id)
  int seen = 1;
};

}  // namespace slamnav::landmarks
