#include "grid_planner.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

namespace slamnav::planner {

void PlanningGrid::set_map(const OccupancyMap& map) {
  map_ = map;
  cost_.compute(map_);
  label_components();
}

void PlanningGrid::update_map(const OccupancyMap& map, int col0, int row0, int col1, int row1) {
  const bool same = map.geometry().width() == map_.geometry().width() && map.geometry().height() == map_.geometry().height() &&
                    map.geometry().origin() == map_.geometry().origin();
  if (!same) return set_map(map);
  map_ = map;
  cost_.update(map_, col0, row0, col1, row1);
  label_components();
}

// Connected passable cells (8-connected, as the planners move): a goal in another component is
// unreachable, known before any search.
void PlanningGrid::label_components() {
  const GridGeometry& g = map_.geometry();
  components_.assign(g.cell_count(), 0);
  int32_t next = 1;
  std::vector<Cell> stack;
  for (size_t i = 0; i < g.cell_count(); ++i) {
    const Cell seed = g.cell_of_index(i);
    if (components_[i] != 0 || !passable(seed)) continue;
    components_[i] = next;
    stack.push_back(seed);
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const Cell n{c.col + dc, c.row + dr};
          if (!g.contains(n) || !passable(n)) continue;
          int32_t& label = components_[g.index(n)];
          if (label != 0) continue;
          label = next;
          stack.push_back(n);
        }
      }
    }
    ++next;
  }
}

bool PlanningGrid::connected(const Cell& start, const Cell& goal) const {
  const GridGeometry& g = map_.geometry();
  if (!g.contains(start) || !g.contains(goal) || component(goal) == 0) return false;
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      const Cell n{start.col + dc, start.row + dr};
      if (g.contains(n) && passable(n) && component(n) == component(goal)) return true;
    }
  }
  return false;
}

std::vector<Eigen::Vector2d> to_world_path(const OccupancyMap& map, const std::vector<Cell>& cells) {
  std::vector<Eigen::Vector2d> out;
  for (size_t i = 0; i < cells.size(); ++i) {
    const bool turn = i == 0 || i + 1 == cells.size() ||
                      (cells[i].col - cells[i - 1].col != cells[i + 1].col - cells[i].col) ||
                      (cells[i].row - cells[i - 1].row != cells[i + 1].row - cells[i].row);
    if (turn) out.push_back(map.geometry().cell_center(cells[i]));
  }
  return out;
}

double path_length(const std::vector<Eigen::Vector2d>& path) {
  double l = 0.0;
  for (size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).norm();
  return l;
}

namespace {

// A* over cells; with `use_cost` the obstacle cost of each entered cell is added (A*+).
class AStar : public Planner {
 public:
  AStar(const PlannerConfig& config, bool use_cost) : config_(config), use_cost_(use_cost) {}
  std::string name() const override { return use_cost_ ? "astar_plus" : "astar"; }

  PlanResult plan(const PlanningGrid& grid, const Eigen::Vector2d& start_w, const Eigen::Vector2d& goal_w) override {
    PlanResult r;
    const OccupancyMap& map = grid.map();
    const GridGeometry& g = map.geometry();
    const Cell start = g.world_to_cell(start_w), goal = g.world_to_cell(goal_w);
    if (!g.contains(start) || !g.contains(goal)) return fail(r, "start or goal outside the map");
    if (!grid.passable(goal)) return fail(r, "the goal is blocked");
    if (!grid.connected(start, goal)) return fail(r, "no path: the goal is not connected to the start");
    const size_t n = g.cell_count();
    if (g_.size() != n) {
      g_.assign(n, 0.0f);
      parent_.assign(n, -1);
      stamp_.assign(n, 0);
      closed_.assign(n, 0);
    }
    ++generation_;
    using Entry = std::pair<float, int32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    const auto idx = [&](const Cell& c) { return static_cast<int32_t>(g.index(c)); };
    const auto h = [&](const Cell& c) {
      const int dx = std::abs(c.col - goal.col), dy = std::abs(c.row - goal.row);
      return static_cast<float>(std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
    };
    const auto seen = [&](int32_t i) { return stamp_[static_cast<size_t>(i)] == generation_; };
    const int32_t s = idx(start), t = idx(goal);
    stamp_[static_cast<size_t>(s)] = generation_;
    g_[static_cast<size_t>(s)] = 0.0f;
    parent_[static_cast<size_t>(s)] = -1;
    closed_[static_cast<size_t>(s)] = 0;
    open.push({h(start), s});
    const float peak = static_cast<float>(grid.cost().peak());
    while (!open.empty()) {
      const auto [f, i] = open.top();
      open.pop();
      if (closed_[static_cast<size_t>(i)] && seen(i)) continue;
      closed_[static_cast<size_t>(i)] = 1;
      ++r.expanded;
      if (i == t) break;
      const Cell c = g.cell_of_index(static_cast<size_t>(i));
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          if (dr == 0 && dc == 0) continue;
          const Cell nb{c.col + dc, c.row + dr};
          if (!g.contains(nb) || !grid.passable(nb)) continue;
          // No corner cutting: a diagonal step needs both of its side cells.
          if (dr != 0 && dc != 0 && (!grid.passable({c.col + dc, c.row}) || !grid.passable({c.col, c.row + dr}))) continue;
          float step = (dr != 0 && dc != 0) ? 1.41421356f : 1.0f;
          if (use_cost_) step += static_cast<float>(config_.cost_weight) * grid.cost().at(nb.col, nb.row) * (16.0f / peak);
          if (map.at(nb) == kCellUnknown) step += static_cast<float>(config_.unknown_cost);
          const int32_t j = idx(nb);
          const float gj = g_[static_cast<size_t>(i)] + step;
          if (seen(j) && (closed_[static_cast<size_t>(j)] || g_[static_cast<size_t>(j)] <= gj)) continue;
          stamp_[static_cast<size_t>(j)] = generation_;
          closed_[static_cast<size_t>(j)] = 0;
          g_[static_cast<size_t>(j)] = gj;
          parent_[static_cast<size_t>(j)] = i;
          open.push({gj + h(nb), j});
        }
      }
    }
    if (!seen(t) || !closed_[static_cast<size_t>(t)]) return fail(r, "no path found");
    for (int32_t i = t; i != -1; i = parent_[static_cast<size_t>(i)]) r.cells.push_back(g.cell_of_index(static_cast<size_t>(i)));
    std::reverse(r.cells.begin(), r.cells.end());
    r.found = true;
    r.cost = g_[static_cast<size_t>(t)];
    r.path = to_world_path(map, r.cells);
    r.length = path_length(r.path);
    return r;
  }

 private:
  static PlanResult& fail(PlanResult& r, const std::string& why) {
    r.found = false;
    r.reason = why;
    return r;
  }
  PlannerConfig config_;
  bool use_cost_;
  std::vector<float> g_;
  std::vector<int32_t> parent_;
  std::vector<uint32_t> stamp_;
  std::vector<uint8_t> closed_;
  uint32_t generation_ = 0;
};

}  // namespace

std::unique_ptr<Planner> make_rrt_star(const PlannerConfig& config);

std::unique_ptr<Planner> make_planner(const std::string& name, const PlannerConfig& config) {
  if (name == "astar") return std::make_unique<AStar>(config, false);
  if (name == "astar_plus") return std::make_unique<AStar>(config, true);
  if (name == "rrt_star") return make_rrt_star(config);
  throw std::invalid_argument("planner '" + name + "' is not known (astar, astar_plus, rrt_star)");
}

}  // namespace slamnav::planner
