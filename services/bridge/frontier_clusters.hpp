#pragma once
// Where exploration can still go, for the view: the frontier cells of a map (a seen-free cell
// next to an unknown one, as the planner defines them) in 8-connected clusters, each shown by
// its centroid. Computed by the bridge from the pathing map it already receives, so no service
// has to publish them.
#include <Eigen/Core>
#include <vector>

#include "slamnav/common/occupancy_map.hpp"

namespace slamnav::bridge {

struct FrontierCluster {
  Eigen::Vector2d centroid;  // world frame (m)
  int cells = 0;
};

// Clusters of at least `min_cells` frontier cells, largest first.
std::vector<FrontierCluster> frontier_clusters(const OccupancyMap& map, int min_cells);

}  // namespace slamnav::bridge
