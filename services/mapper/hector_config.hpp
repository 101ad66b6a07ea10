#pragma once
// Settings of the Hector-style matcher (--method hector, docs/mapper.md "Hector"): scan-to-map
// Gauss-Newton on a log-odds occupancy grid pyramid, no odometry (Kohlbrecher et al. 2011).
// Defaults are hector_mapping's where it has one (3 levels, a map update after 0.4 m or
// 0.9 rad, update factors 0.4 free and 0.9 occupied); the finest cell is the project's 5 cm
// rather than Hector's 2.5 cm (docs/mapper.md says why).
#include "slamnav/common/config.hpp"

namespace slamnav::mapper {

struct HectorConfig {
  double resolution = 0.05;  // m, finest level; each coarser level doubles it
  int levels = 3;
  int iterations = 20;  // Gauss-Newton steps per level at most
  // The log-odds added per beam: log(p / (1 - p)) of hector_mapping's update factors.
  double free_probability = 0.4;
  double occupied_probability = 0.9;
  double log_odds_limit = 8.0;  // |log-odds| of a cell stays within this
  // Beyond Hector: the sensor's range noise, sigma = max(range_sigma, range_sigma_fraction *
  // range); a beam passes (clears) no cell within two sigma of its end, which a noisy range may
  // fall short of as well as beyond. 0 = hector_mapping's: clear to the end. With the X4's
  // (deploy/config/mapper-hector.yaml) the room lap's error at the stop halved
  // (docs/controller.md).
  double range_sigma = 0.0;           // m
  double range_sigma_fraction = 0.0;  // of the range
  // The map is updated with a scan once the pose moved this far from the last update's.
  double update_distance = 0.4;  // m
  double update_angle = 0.9;     // rad
  // Gauss-Newton turns at most this much per step (hector_mapping's 0.2 rad).
  double max_angle_step = 0.2;  // rad
  // The next scan is matched from the last pose moved on at the last scans' velocity (none:
  // from the last pose, as hector_mapping without an external estimate).
  bool constant_velocity = true;
  // Beyond Hector: before Gauss-Newton, the poses within these half-widths of the prior are
  // scored on the coarsest grid (sum of M over every search_point_step-th point) and the best
  // starts the descent. Without odometry a turn that starts between two scans is not in the
  // prior, and Gauss-Newton's reach is about a coarse cell; 0 turns the search off.
  double search_angle = 0.35;         // rad
  double search_angle_step = 0.0175;  // rad
  double search_xy = 0.0;             // m; the step is the coarsest cell
  int search_point_step = 4;
  // A match whose residual RMS (1 - M over the points) exceeds this is counted as poor.
  double max_residual = 0.5;
  // The published and saved map draws the scans drawn into the grids, one per update_distance
  // rather than ten a second: a cell is an obstacle after this many of them hit it
  // (map.obstacle_hits for the icp methods).
  int obstacle_hits = 1;
  template <class V>
  void visit(V& v) {
    v("resolution", resolution, config::in_range(0.005, 1.0));
    v("levels", levels, config::in_range(1, 6));
    v("iterations", iterations, config::in_range(1, 100));
    v("free_probability", free_probability, config::in_range(0.01, 0.5));
    v("occupied_probability", occupied_probability, config::in_range(0.5, 0.99));
    v("log_odds_limit", log_odds_limit, config::in_range(0.5, 50.0));
    v("range_sigma", range_sigma, config::in_range(0.0, 1.0));
    v("range_sigma_fraction", range_sigma_fraction, config::in_range(0.0, 0.5));
    v("update_distance", update_distance, config::in_range(0.0, 10.0));
    v("update_angle", update_angle, config::in_range(0.0, 7.0));
    v("max_angle_step", max_angle_step, config::in_range(0.001, 3.2));
    v("constant_velocity", constant_velocity);
    v("search_angle", search_angle, config::in_range(0.0, 3.2));
    v("search_angle_step", search_angle_step, config::in_range(0.001, 1.0));
    v("search_xy", search_xy, config::in_range(0.0, 5.0));
    v("search_point_step", search_point_step, config::in_range(1, 1000));
    v("max_residual", max_residual, config::in_range(0.0, 1.0));
    v("obstacle_hits", obstacle_hits, config::in_range(1, 60000));
  }
};

}  // namespace slamnav::mapper
