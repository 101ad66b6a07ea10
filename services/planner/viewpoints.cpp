#include "viewpoints.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <limits>
#include <queue>

#include "frontiers.hpp"

namespace slamnav::planner {

namespace {
// An unknown cell that is part of unknown space, not a gap between two of the LIDAR's rays far
// from where it stood (those are one cell wide: at most two unknown 4-neighbours).
bool unknown_space(const OccupancyMap& map, const Cell& c) {
  const GridGeometry& g = map.geometry();
  int unknown = 0;
  for (const Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
    const Cell n{c.col + d.col, c.row + d.row};
    unknown += !g.contains(n) || map.at(n) == kCellUnknown;
  }
  return unknown >= 3;
}
}  // namespace

double visible_unknown_area(const OccupancyMap& map, const Cell& from,
                            const ViewpointConfig& config) {
  const GridGeometry& g = map.geometry();
  if (!g.contains(from)) return 0.0;
  const double res = g.resolution();
  const double dtheta = 2.0 * M_PI / config.rays;
  const int steps = static_cast<int>(config.sensor_range / res);
  double area = 0.0;
  for (int k = 0; k < config.rays; ++k) {
    const double dc = std::cos(k * dtheta), dr = std::sin(k * dtheta);
    for (int s = 1; s <= steps; ++s) {
      const Cell c{from.col + static_cast<int>(std::lround(dc * s)),
                   from.row + static_cast<int>(std::lround(dr * s))};
      if (!g.contains(c)) break;
      const uint8_t v = map.at(c);
      if (v == kCellOccupied) break;
      if (v == kCellUnknown && unknown_space(map, c)) area += s * res * dtheta * res;  // r dθ dr
    }
  }
  return area;
}

std::vector<float> free_space_distances(const PlanningGrid& grid, const Cell& robot) {
  const OccupancyMap& map = grid.map();
  const GridGeometry& g = map.geometry();
  std::vector<float> dist(g.cell_count(), std::numeric_limits<float>::infinity());
  if (!g.contains(robot)) return dist;
  using Item = std::pair<float, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[g.index(robot)] = 0.0f;
  open.push({0.0f, g.index(robot)});
  const float res = static_cast<float>(g.resolution());
  const float diagonal = res * static_cast<float>(M_SQRT2);
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const Cell c = g.cell_of_index(i);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if (dr == 0 && dc == 0) continue;
        const Cell n{c.col + dc, c.row + dr};
        if (!g.contains(n)) continue;
        // Through known free cells only; near the robot also the padding it may stand in.
        const uint8_t v = map.at(n);
        if (v != kCellFree && !(v == kCellOccupied && grid.near_robot(n, robot))) continue;
        const float nd = d + (dr != 0 && dc != 0 ? diagonal : res);
        const size_t j = g.index(n);
        if (nd < dist[j]) {
          dist[j] = nd;
          open.push({nd, j});
        }
      }
    }
  }
  return dist;
}

namespace {

// Chessboard distance (cells) to the nearest frontier cell, up to `reach` (farther: reach + 1).
std::vector<int> frontier_proximity(const OccupancyMap& map, int reach) {
  const GridGeometry& g = map.geometry();
  std::vector<int> near(g.cell_count(), reach + 1);
  std::deque<Cell> queue;
  for (int r = 0; r < g.height(); ++r) {
    for (int c = 0; c < g.width(); ++c) {
      if (!is_frontier(map, {c, r})) continue;
      near[g.index({c, r})] = 0;
      queue.push_back({c, r});
    }
  }
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    const int d = near[g.index(c)];
    if (d >= reach) continue;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const Cell n{c.col + dc, c.row + dr};
        if (!g.contains(n) || near[g.index(n)] <= d + 1) continue;
        near[g.index(n)] = d + 1;
        queue.push_back(n);
      }
    }
  }
  return near;
}

bool clear_around(const OccupancyMap& map, const Cell& c, int radius) {
  const GridGeometry& g = map.geometry();
  for (int dr = -radius; dr <= radius; ++dr) {
    for (int dc = -radius; dc <= radius; ++dc) {
      const Cell n{c.col + dc, c.row + dr};
      if (!g.contains(n) || map.at(n) != kCellFree) return false;
    }
  }
  return true;
}

// Unknown space (unknown_space cells) in boxes of the map in O(1): a summed-area table.
class UnknownCounts {
 public:
  explicit UnknownCounts(const OccupancyMap& map)
      : width_(map.geometry().width() + 1),
        sums_(static_cast<size_t>(width_) * (map.geometry().height() + 1), 0) {
    const GridGeometry& g = map.geometry();
    for (int r = 0; r < g.height(); ++r) {
      for (int c = 0; c < g.width(); ++c) {
        const int here = map.at({c, r}) == kCellUnknown && unknown_space(map, {c, r});
        at(c + 1, r + 1) = here + at(c, r + 1) + at(c + 1, r) - at(c, r);
      }
    }
  }
  // Cells within `radius` cells (a square) of `centre`, clipped to the map.
  int around(const Cell& centre, int radius) const {
    const int w = width_ - 1, h = static_cast<int>(sums_.size() / width_) - 1;
    const int c0 = std::max(0, centre.col - radius), c1 = std::min(w, centre.col + radius + 1);
    const int r0 = std::max(0, centre.row - radius), r1 = std::min(h, centre.row + radius + 1);
    if (c0 >= c1 || r0 >= r1) return 0;
    return get(c1, r1) - get(c0, r1) - get(c1, r0) + get(c0, r0);
  }

 private:
  int& at(int c, int r) { return sums_[static_cast<size_t>(r) * width_ + c]; }
  int get(int c, int r) const { return sums_[static_cast<size_t>(r) * width_ + c]; }
  int width_;
  std::vector<int> sums_;
};

Viewpoint scored(const OccupancyMap& map, const ViewpointConfig& config, const Cell& c,
                 double path) {
  Viewpoint v;
  v.cell = c;
  v.gain = visible_unknown_area(map, c, config);
  v.path = path;
  v.score = v.gain * std::exp(-config.distance_decay * path);
  return v;
}

}  // namespace

ViewpointChoice choose_viewpoint(const PlanningGrid& grid, const Cell& robot,
                                 const ViewpointConfig& config, const std::vector<Cell>& excluded,
                                 int excluded_radius, const std::optional<Cell>& current,
                                 ViewpointSearch search) {
  const OccupancyMap& map = grid.map();
  const GridGeometry& g = map.geometry();
  ViewpointChoice out;
  if (!g.contains(robot)) return out;
  const double res = g.resolution();
  const auto dist = free_space_distances(grid, robot);
  const int reach = static_cast<int>(std::ceil(config.reach / res));
  const auto near = frontier_proximity(map, reach);
  const int step = std::max(1, static_cast<int>(std::lround(config.spacing / res)));
  const int clearance = static_cast<int>(std::ceil(config.clearance / res));
  // The ray-cast is the cost: candidates are cast in the order of an upper bound on their
  // score (the unknown space in the box around them, with a margin for the polar weights) and
  // the search stops when no bound left beats the best score cast.
  const UnknownCounts unknown(map);
  const int range_cells = static_cast<int>(std::ceil(config.sensor_range / res));
  std::vector<std::pair<double, Cell>> bounded;
  for (int r = 0; r < g.height(); r += step) {
    for (int c = 0; c < g.width(); c += step) {
      const Cell cell{c, r};
      const size_t i = g.index(cell);
      if (near[i] > reach || !std::isfinite(dist[i]) || !clear_around(map, cell, clearance) ||
          near_excluded(cell, excluded, excluded_radius))
        continue;
      ++out.candidates;
      const double bound = 1.5 * unknown.around(cell, range_cells) * res * res + 0.5;
      if (search == ViewpointSearch::kPruned && bound < config.min_gain) continue;
      bounded.emplace_back(bound * std::exp(-config.distance_decay * dist[i]), cell);
    }
  }
  std::sort(bounded.begin(), bounded.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [bound, cell] : bounded) {
    if (search == ViewpointSearch::kPruned && out.best && bound <= out.best->score) break;
    const Viewpoint v = scored(map, config, cell, dist[g.index(cell)]);
    if (v.gain >= config.min_gain && (!out.best || v.score > out.best->score)) out.best = v;
  }
  if (current && g.contains(*current) && std::isfinite(dist[g.index(*current)]))
    out.current = scored(map, config, *current, dist[g.index(*current)]);
  return out;
}

}  // namespace slamnav::planner
