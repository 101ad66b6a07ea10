#pragma once
// Next-best-view exploration goals (docs/planner.md, "gain"): candidate viewpoints on known
// free cells near frontiers, each scored by the unknown area a LIDAR standing there would see
// (a ray-cast on the current map, rays stopped by walls) discounted by the path cost of getting
// there, gain * exp(-distance_decay * path) (Bircher et al. 2016, after González-Baños and
// Latombe 2002).
// A frontier no viewpoint sees enough of is a closed shadow: not chased.
#include <optional>
#include <vector>

#include "grid_planner.hpp"

namespace slamnav::planner {

struct Viewpoint {
  Cell cell;
  double gain = 0.0;   // m² of unknown it sees
  double path = 0.0;   // m through known free space from the robot
  double score = 0.0;  // gain * exp(-distance_decay * path)
};

// m² of unknown a sensor at `from` sees within sensor_range: `rays` rays, each stopped by an
// occupied cell or the grid's edge, each unknown sample weighted by its polar area element
// (r dθ dr), so a far region counts its area, not the few cells the rays happen to cross.
// Unknown cells with fewer than three unknown 4-neighbours (gaps between the LIDAR's rays far
// from where it stood) count nothing.
double visible_unknown_area(const OccupancyMap& map, const Cell& from,
                            const ViewpointConfig& config);

// Path length (m, 8-connected, diagonal sqrt 2) from the robot to every known free cell
// reachable through known free cells (and the padding the robot stands in); +inf elsewhere.
std::vector<float> free_space_distances(const PlanningGrid& grid, const Cell& robot);

struct ViewpointChoice {
  std::optional<Viewpoint> best;     // nullopt: no viewpoint reveals min_gain (area closed)
  std::optional<Viewpoint> current;  // the current goal scored on this map (for hysteresis)
  int candidates = 0;
};

// kPruned casts candidates in the order of a bound on their score and stops when none left can
// win; kExhaustive casts every one (the oracle the pruned search is tested against).
enum class ViewpointSearch { kPruned, kExhaustive };

// The best-scoring viewpoint with at least min_gain, none within `excluded_radius` cells of an
// `excluded` cell (goals given up); and `current`, if given and reachable, scored the same way.
ViewpointChoice choose_viewpoint(const PlanningGrid& grid, const Cell& robot,
                                 const ViewpointConfig& config,
                                 const std::vector<Cell>& excluded = {}, int excluded_radius = 10,
                                 const std::optional<Cell>& current = std::nullopt,
                                 ViewpointSearch search = ViewpointSearch::kPruned);

}  // namespace slamnav::planner
