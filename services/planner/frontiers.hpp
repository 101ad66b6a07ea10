#pragma once
// Exploration goals. Frontier-based exploration (Yamauchi 1997): a frontier cell is a seen-free
// cell next to an unknown one. The target is the first frontier cell of a large enough frontier
// reached by a breadth-first search from the robot over free, unpadded cells.
#include <optional>

#include "grid_planner.hpp"

namespace slamnav::planner {

// The nearest reachable frontier cell (path distance) of a frontier with at least
// `min_size` cells, facing at least `min_unknown_area` unknown cells (a shadow behind a desk is
// not worth the trip; an unseen room is); nullopt when the known area is closed (exploration
// complete). Frontier cells within `excluded_radius` cells of an `excluded` cell (goals given
// up) are skipped.
std::optional<Cell> nearest_frontier(const PlanningGrid& grid, const Cell& robot, int min_size,
                                     int min_unknown_area = 1,
                                     const std::vector<Cell>& excluded = {},
                                     int excluded_radius = 10);
bool is_frontier(const OccupancyMap& map, const Cell& c);
// Whether `c` lies within `radius` cells (a square) of one of `excluded` (goals given up).
bool near_excluded(const Cell& c, const std::vector<Cell>& excluded, int radius);

// The thesis's strategy: a goal outside the known map. The nearest cell on the map's edge that
// the robot can reach (through free or unknown cells); nullopt when none is: the area is closed.
// Edge cells within `excluded_radius` cells of an `excluded` cell (goals given up) are skipped.
std::optional<Cell> nearest_way_out(const PlanningGrid& grid, const Cell& robot,
                                    const std::vector<Cell>& excluded = {},
                                    int excluded_radius = 10);

}  // namespace slamnav::planner
