#pragma once
// The graph mapper's raw file (graph.bin in a map folder): its scans, submaps and constraints,
// so that a restarted mapper goes on with the graph rather than with a flat map.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "slamnav/common/pose2.hpp"
#include "slamnav/common/pose_graph.hpp"

namespace slamnav::mapper {

struct SavedGraph {
  struct Node {
    Pose2 local, global;
    Eigen::Vector2d sensor = Eigen::Vector2d::Zero();
    bool inserted = false;
    std::vector<Eigen::Vector2d> points;  // robot frame; only for inserted scans
  };
  struct Submap {
    Pose2 origin, global;
    int first_scan = 0;
    double path_at_start = 0.0, path_at_end = 0.0;
    std::vector<int> scan_ids;
  };
  Pose2 map_from_odom;  // the front end's, in the global frame
  double path = 0.0, path_at_last_loop = 0.0;
  std::vector<Node> nodes;
  std::vector<Submap> submaps;
  std::vector<GraphConstraint> constraints;
  std::vector<int> window;  // the scans of the front end's local map
};

void save_graph(const std::string& path, const SavedGraph& graph);
// Throws std::runtime_error naming the file and what is wrong: counts that do not fit it, values
// that are not finite, ids of scans or submaps it does not hold.
SavedGraph load_graph(const std::string& path);

}  // namespace slamnav::mapper
