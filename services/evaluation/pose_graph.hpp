#pragma once
// 2D pose graphs in g2o format (VERTEX_SE2 id x y theta; EDGE_SE2 i j dx dy dtheta followed by
// the upper triangle of the 3x3 information matrix), for testing a loop-closure back end.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "dataset.hpp"
#include "slamnav/common/pose_graph.hpp"

namespace slamnav::eval {

struct PoseGraph {
  std::map<int, Pose2> vertices;  // may be empty (M3500 ships edges only)
  std::vector<GraphConstraint> edges;
  ReadReport report;
};

PoseGraph read_g2o(const std::string& path);

}  // namespace slamnav::eval
