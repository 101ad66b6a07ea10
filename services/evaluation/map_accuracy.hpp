#pragma once
// Map accuracy as the thesis measured it (Table 4.9): distances between walls in the map
// against the same distances measured in the world. A span is a free point between two
// walls and a direction; its length is wall to wall through the point.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "slamnav/common/occupancy_map.hpp"

namespace slamnav::eval {

struct FeatureSpan {
  std::string name;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // a free point between the two walls (m)
  double direction = 0.0;                           // rad
  double length = 0.0;                              // true wall-to-wall distance (m)
};

// Wall-to-wall distance through `point` along `direction` in `map`: each side ends at the
// centre of the first occupied cell, projected on the direction (samples every resolution / 4).
// nullopt when a side meets no wall within max_length or leaves the map.
std::optional<double> measure_span(const OccupancyMap& map, const Eigen::Vector2d& point,
                                   double direction, double max_length = 100.0);

struct SpanError {
  std::string name;
  double truth = 0.0;
  std::optional<double> measured;
  double error() const { return measured ? *measured - truth : 0.0; }
};
std::vector<SpanError> map_accuracy(const OccupancyMap& map, const std::vector<FeatureSpan>& spans);
// The largest |error| over the spans that found both walls. Throws std::invalid_argument when
// none did (or there are none): a map error over nothing is not a zero.
double largest_span_error(const std::vector<SpanError>& errors);

// The area the map knows to be free (m²): free cells times the cell area. Exploration runs in
// worlds of different sizes compare by it (time per explored area).
double free_area_m2(const OccupancyMap& map);

// A map quality figure that needs no reference: the share of occupied cells that are crisp,
// i.e. have a free neighbour on one side and none on the opposite side (in one of the four
// directions through the cell). A wall seen from a room is crisp; a speckle in free space, a
// wall drawn twice a few cells apart, and the inside of a smeared band are not. Throws
// std::invalid_argument when the map has no occupied cell.
double crisp_share(const OccupancyMap& map);

// Obstacles that are not there: the area (m²) of the map's occupied cells whose centre lies
// farther than `tolerance` from the centre of every occupied cell of `surfaces` (the world's
// own, e.g. the simulator's world_map), in the same frame. A walking person's trail left in
// the map counts; a wall drawn a few centimetres off does not. Throws std::invalid_argument
// when the map has no occupied cell or the tolerance is not positive.
double stray_obstacle_area(const OccupancyMap& map, const OccupancyMap& surfaces, double tolerance);

// The map with its occupied cells within `reach` of any of `centres` made free, but for those
// within `tolerance` of a surface of `surfaces` (the world's: a wall the person walked beside
// stays): a person in view when the map was saved is an obstacle that is there, not one left
// behind, and not a wall. Returns the map and the area (m²) so left out.
std::pair<OccupancyMap, double> without_obstacles_near(const OccupancyMap& map,
                                                       const std::vector<Eigen::Vector2d>& centres,
                                                       double reach, const OccupancyMap& surfaces,
                                                       double tolerance);

// Spans file: one span per line, "name x y direction_rad length_m" ('#' comments).
std::vector<FeatureSpan> read_spans(const std::string& path);
void write_spans(const std::string& path, const std::vector<FeatureSpan>& spans);

}  // namespace slamnav::eval
