#pragma once
// Path planning on the pathing map: one interface, A* (8-connected, 1 / sqrt 2 steps), A*+
// (A* plus the obstacle cost, a soft push away from walls) and RRT* (seeded).
#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "cost_map.hpp"
#include "planner_config.hpp"
#include "slamnav/common/occupancy_map.hpp"

namespace slamnav::planner {

// The map as the planners see it, rebuilt when a new pathing map arrives.
class PlanningGrid {
 public:
  PlanningGrid(const PlannerConfig& config) : config_(config), cost_(config.cost_size) {}
  void set_map(const OccupancyMap& map);
  // The same geometry with cells in the given box changed: incremental cost and components.
  void update_map(const OccupancyMap& map, int col0, int row0, int col1, int row1);

  const OccupancyMap& map() const { return map_; }
  const CostMap& cost() const { return cost_; }
  bool has_map() const { return map_.geometry().width() > 1; }
  bool inside(const Cell& c) const { return map_.geometry().contains(c); }
  bool passable(const Cell& c) const {
    const uint8_t v = map_.at(c);
    return v != kCellOccupied && (v != kCellUnknown || config_.unknown_passable);
  }
  // Cells reachable from each other share a component id (0 = not passable).
  int32_t component(const Cell& c) const { return components_[map_.geometry().index(c)]; }
  // Whether a path can exist; the start may stand in the padding (a pose near a wall), so any
  // passable neighbour of it counts.
  bool connected(const Cell& start, const Cell& goal) const;
  const PlannerConfig& config() const { return config_; }
  // A pose near a wall stands in the pathing map's padding: cells within the padding's reach
  // (robot_radius in cells, plus one) of the robot's cell do not block the way out.
  bool near_robot(const Cell& c, const Cell& robot) const {
    const int reach =
        static_cast<int>(std::ceil(config_.robot_radius / map_.geometry().resolution() - 1e-9)) + 1;
    return std::abs(c.col - robot.col) <= reach && std::abs(c.row - robot.row) <= reach;
  }

  // The grid with a one-cell blocked border, for search loops without bounds checks: index
  // (row + 1) * padded_width() + col + 1.
  int padded_width() const { return map_.geometry().width() + 2; }
  const std::vector<uint8_t>& padded_passable() const { return padded_passable_; }
  // Extra step cost of entering each padded cell: the obstacle cost (A*+) and unknown space.
  const std::vector<float>& padded_obstacle_cost() const { return padded_obstacle_cost_; }
  const std::vector<float>& padded_unknown_cost() const { return padded_unknown_cost_; }
  // Changes with every new map: planners cache what they derive from it by this.
  uint64_t version() const { return version_; }

 private:
  void label_components();
  void build_padded();
  PlannerConfig config_;
  OccupancyMap map_;
  CostMap cost_;
  std::vector<int32_t> components_;
  std::vector<uint8_t> padded_passable_;
  std::vector<float> padded_obstacle_cost_, padded_unknown_cost_;
  uint64_t version_ = 0;
};

struct PlanResult {
  bool found = false;
  std::vector<Cell> cells;            // start .. goal
  std::vector<Eigen::Vector2d> path;  // world points (corners of the cell path), start .. goal
  double length = 0.0;                // m
  double cost = 0.0;                  // planner's own cost
  size_t expanded = 0;
  std::string reason;  // why not found
};

// An entry of a search's open list (a min-heap with std::greater<>): ties in key go to the
// deeper node (larger g), far fewer expansions in open space and still optimal.
struct OpenEntry {
  float key, g;
  int32_t i;
  bool operator>(const OpenEntry& o) const { return key > o.key || (key == o.key && g < o.g); }
};

// Why no path can exist from start to goal (a cell off the map, the goal blocked, the goal not
// connected to the start); empty when one may. Every planner checks this first.
std::string why_unplannable(const PlanningGrid& grid, const Cell& start, const Cell& goal);
// Marks `r` as not found, for `why`.
PlanResult& not_found(PlanResult& r, const std::string& why);

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual PlanResult plan(const PlanningGrid& grid, const Eigen::Vector2d& start,
                          const Eigen::Vector2d& goal) = 0;
};

// Throws std::invalid_argument for an unknown name.
std::unique_ptr<Planner> make_planner(const std::string& name, const PlannerConfig& config);

// The world path of a cell path, with straight runs merged.
std::vector<Eigen::Vector2d> to_world_path(const OccupancyMap& map, const std::vector<Cell>& cells);
double path_length(const std::vector<Eigen::Vector2d>& path);
// The point `distance` metres along `path` from its start (its last point beyond its length).
Eigen::Vector2d point_along(const std::vector<Eigen::Vector2d>& path, double distance);
// How far along `path` from its start its point nearest `p` lies (m).
double distance_along(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p);

}  // namespace slamnav::planner
