#pragma once
// 2D pose graphs in g2o format (VERTEX_SE2 id x y theta; EDGE_SE2 i j dx dy dtheta followed by
// the upper triangle of the 3x3 information matrix), for testing a loop-closure back end.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "dataset.hpp"

namespace slamnav::eval {

struct PoseGraphEdge {
  int from = 0;
  int to = 0;
  Pose2 measurement;  // pose of `to` in the frame of `from`
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
};

struct PoseGraph {
  std::map<int, Pose2> vertices;  // may be empty (M3500 ships edges only)
  std::vector<PoseGraphEdge> edges;
  ReadReport report;
};

PoseGraph read_g2o(const std::string& path);

}  // namespace slamnav::eval
