#pragma once
// A pose-graph constraint: the measured pose of node `to` in the frame of node `from`, with its
// information matrix. g2o's EDGE_SE2 reads into it; the graph mapper builds and solves them.
#include <Eigen/Core>

#include "slamnav/common/pose2.hpp"

namespace slamnav {

struct GraphConstraint {
  int from = 0;
  int to = 0;
  Pose2 measurement;  // pose of `to` in the frame of `from`
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  bool robust = false;  // a robust loss (loop closures); plain least squares otherwise
};

// The information of independent errors of sigma_xy in x and y and sigma_theta in heading.
inline Eigen::Matrix3d information_of(double sigma_xy, double sigma_theta) {
  const double xy = 1.0 / (sigma_xy * sigma_xy);
  return Eigen::Vector3d(xy, xy, 1.0 / (sigma_theta * sigma_theta)).asDiagonal();
}

}  // namespace slamnav
