#include "frontiers.hpp"

#include <cmath>
#include <cstdlib>
#include <deque>

namespace slamnav::planner {

bool is_frontier(const OccupancyMap& map, const Cell& c) {
  const GridGeometry& g = map.geometry();
  if (!g.contains(c) || map.at(c) != kCellFree) return false;
  for (const Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
    const Cell n{c.col + d.col, c.row + d.row};
    if (g.contains(n) && map.at(n) == kCellUnknown) return true;
  }
  return false;
}

bool near_excluded(const Cell& c, const std::vector<Cell>& excluded, int radius) {
  for (const Cell& e : excluded) {
    if (std::abs(e.col - c.col) <= radius && std::abs(e.row - c.row) <= radius) return true;
  }
  return false;
}

namespace {
// Cells of the frontier through `seed` (8-connected), up to `enough`.
int frontier_size(const OccupancyMap& map, const Cell& seed, int enough,
                  std::vector<uint8_t>& marked) {
  const GridGeometry& g = map.geometry();
  std::vector<Cell> stack = {seed};
  marked[g.index(seed)] = 1;
  int size = 0;
  while (!stack.empty() && size < enough) {
    const Cell c = stack.back();
    stack.pop_back();
    ++size;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const Cell n{c.col + dc, c.row + dr};
        if (!g.contains(n) || marked[g.index(n)] || !is_frontier(map, n)) continue;
        marked[g.index(n)] = 1;
        stack.push_back(n);
      }
    }
  }
  return size;
}
// Unknown cells reachable through unknown cells (4-connected) from the unknown neighbours of
// frontier cell `c`, up to `enough`. Cells counted once stay marked: a pocket too small for one
// of its frontier cells is too small for the others.
int unknown_area_beyond(const OccupancyMap& map, const Cell& c, int enough,
                        std::vector<uint8_t>& marked) {
  const GridGeometry& g = map.geometry();
  std::vector<Cell> stack;
  int area = 0;
  const auto visit = [&](const Cell& n) {
    if (!g.contains(n) || marked[g.index(n)] || map.at(n) != kCellUnknown) return;
    marked[g.index(n)] = 1;
    stack.push_back(n);
  };
  for (const Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}})
    visit({c.col + d.col, c.row + d.row});
  while (!stack.empty() && area < enough) {
    const Cell u = stack.back();
    stack.pop_back();
    ++area;
    for (const Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}})
      visit({u.col + d.col, u.row + d.row});
  }
  return area + static_cast<int>(stack.size());
}

}  // namespace

std::optional<Cell> nearest_frontier(const PlanningGrid& grid, const Cell& robot, int min_size,
                                     int min_unknown_area, const std::vector<Cell>& excluded,
                                     int excluded_radius) {
  const OccupancyMap& map = grid.map();
  const GridGeometry& g = map.geometry();
  if (!g.contains(robot)) return std::nullopt;
  std::vector<uint8_t> visited(g.cell_count(), 0), marked(g.cell_count(), 0),
      pocket(g.cell_count(), 0);
  std::deque<Cell> queue = {robot};
  visited[g.index(robot)] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    if (is_frontier(map, c) && !marked[g.index(c)] &&
        !near_excluded(c, excluded, excluded_radius) &&
        frontier_size(map, c, min_size, marked) >= min_size &&
        unknown_area_beyond(map, c, min_unknown_area, pocket) >= min_unknown_area) {
      return c;
    }
    for (const Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
      const Cell n{c.col + d.col, c.row + d.row};
      if (!g.contains(n) || visited[g.index(n)]) continue;
      visited[g.index(n)] = 1;
      // Through free cells only; near the robot also the padding it may stand in.
      if (map.at(n) == kCellFree || (map.at(n) == kCellOccupied && grid.near_robot(n, robot)))
        queue.push_back(n);
    }
  }
  return std::nullopt;
}

std::optional<Cell> nearest_way_out(const PlanningGrid& grid, const Cell& robot,
                                    const std::vector<Cell>& excluded, int excluded_radius) {
  const GridGeometry& g = grid.map().geometry();
  if (!g.contains(robot)) return std::nullopt;
  std::optional<Cell> best;
  double best_d = INFINITY;
  const auto consider = [&](const Cell& c) {
    if (!grid.passable(c) || !grid.connected(robot, c)) return;
    if (near_excluded(c, excluded, excluded_radius)) return;
    const double d = std::hypot(c.col - robot.col, c.row - robot.row);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  };
  for (int c = 0; c < g.width(); ++c) {
    consider({c, 0});
    consider({c, g.height() - 1});
  }
  for (int r = 1; r + 1 < g.height(); ++r) {
    consider({0, r});
    consider({g.width() - 1, r});
  }
  return best;
}

}  // namespace slamnav::planner
