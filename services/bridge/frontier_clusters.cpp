#include "bridge/frontier_clusters.hpp"

#include <algorithm>

#include "planner/frontiers.hpp"

namespace slamnav::bridge {

namespace {

// The cluster around `seed` by a flood fill over 8-connected frontier cells, marking `seen`.
FrontierCluster flood(const OccupancyMap& map, const Cell& seed, std::vector<bool>& seen) {
  const GridGeometry& g = map.geometry();
  std::vector<Cell> stack = {seed};
  seen[g.index(seed)] = true;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  FrontierCluster cluster;
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    sum += g.cell_center(c);
    ++cluster.cells;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const Cell n{c.col + dc, c.row + dr};
        if (!g.contains(n) || seen[g.index(n)] || !planner::is_frontier(map, n)) continue;
        seen[g.index(n)] = true;
        stack.push_back(n);
      }
  }
  cluster.centroid = sum / cluster.cells;
  return cluster;
}

}  // namespace

std::vector<FrontierCluster> frontier_clusters(const OccupancyMap& map, int min_cells) {
  const GridGeometry& g = map.geometry();
  std::vector<bool> seen(map.cells().size(), false);
  std::vector<FrontierCluster> clusters;
  const auto& cells = map.cells();
  for (size_t i = 0; i < seen.size(); ++i) {
    if (seen[i] || cells[i] != kCellFree) continue;  // most cells, without finding their cell
    const Cell c = g.cell_of_index(i);
    if (!planner::is_frontier(map, c)) continue;
    FrontierCluster cluster = flood(map, c, seen);
    if (cluster.cells >= min_cells) clusters.push_back(cluster);
  }
  std::sort(clusters.begin(), clusters.end(),
            [](const FrontierCluster& a, const FrontierCluster& b) { return a.cells > b.cells; });
  return clusters;
}

}  // namespace slamnav::bridge
