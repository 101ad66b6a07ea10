#pragma once
// Settings of the ICP mapper (thesis 3.5 and what goes beyond it); docs/mapper.md explains each.
#include <string>
#include <vector>

#include "slamnav/common/pose2.hpp"

#include "gmapping_config.hpp"
#include "hector_config.hpp"
#include "slamnav/common/config.hpp"

namespace slamnav::mapper {

struct MapConfig {
  double resolution = 0.05;  // m per cell (the thesis's 5 cm)
  std::string storage =
      "sparse";                // "sparse": 1 x 1 m blocks in a hash map; "dense": a fixed window
  double dense_size = 30.0;    // m, side of the dense window centred on the start
  int obstacle_hits = 5;       // observations before a cell is an obstacle (suppresses glass)
  double robot_radius = 0.30;  // m, pathing map: every cell this close to an obstacle is blocked
  bool ray_clearing = true;    // free space along each beam lowers a cell's evidence (log-odds)
  // A beam meeting a wall at a grazing angle runs through the wall's own cells before its end:
  // leave those (within 1.5 cells of the surface) uncleared, and any cell whose own wall surface
  // a passing beam meets at less than about 14 degrees; it keeps long corridor walls
  // (docs/mapper.md, "Grazing beams", says where it helps and where not).
  bool keep_grazed_walls = false;
  // m around the sensor at each scan: the robot's own body (as the mapper's range_min), where no
  // wall can be. A beam passing such a cell lowers it even where keep_grazed_walls would keep it:
  // a person walking ahead in a corridor leaves a row of hits along the robot's own lane, which
  // the beams along the corridor only graze.
  double traversed_radius = 0.15;
  // Cells: a beam lowers only the cells whose centre lies within this of it (0.5 = every cell
  // it crosses); less keeps thin wall ends (door jambs) that beams through a door clip
  // (docs/mapper.md, "Door jambs").
  double clear_cell_core = 0.5;
  double log_odds_hit = 0.85;   // added at a beam's end
  double log_odds_miss = -0.4;  // added to each cell a beam passes through
  double log_odds_min = -2.0;
  double log_odds_max = 3.5;
  double nearest_radius = 0.35;  // m, how far the nearest-reference field reaches from each point
  double normal_radius = 0.15;   // m, neighbours used for a reference point's normal
  template <class V>
  void visit(V& v) {
    v("resolution", resolution, config::in_range(0.005, 1.0));
    v("storage", storage, config::one_of({"sparse", "dense"}));
    v("dense_size", dense_size, config::in_range(1.0, 1000.0));
    v("obstacle_hits", obstacle_hits, config::in_range(1, 60000));
    v("robot_radius", robot_radius, config::in_range(0.0, 5.0));
    v("ray_clearing", ray_clearing);
    v("keep_grazed_walls", keep_grazed_walls);
    v("traversed_radius", traversed_radius, config::in_range(0.0, 5.0));
    v("clear_cell_core", clear_cell_core, config::in_range(0.0, 0.5));
    v("log_odds_hit", log_odds_hit, config::in_range(0.01, 10.0));
    v("log_odds_miss", log_odds_miss, config::in_range(-10.0, -0.01));
    v("log_odds_min", log_odds_min, config::in_range(-100.0, -0.01));
    v("log_odds_max", log_odds_max, config::in_range(0.01, 100.0));
    v("nearest_radius", nearest_radius, config::in_range(0.01, 5.0));
    v("normal_radius", normal_radius, config::in_range(0.01, 1.0));
  }
};

// The scan matchers by name, as make_matcher builds them (point_to_line_icp.cpp).
const std::vector<std::string>& matcher_names();

struct MatchConfig {
  std::string matcher =
      "icp";  // "icp" (ours: point-to-line, grid-indexed) or "icp-pcl" (reference)
  int max_iterations = 30;
  double max_correspondence = 0.3;     // m, first iterations; shrinks to min_correspondence
  double min_correspondence = 0.3;     // m; equal to max: no shrinking (docs/mapper.md, Matchers)
  int point_to_point_iterations = 10;  // the first iterations match point to point (wider basin)
  double robust_scale = 0.15;          // m, Cauchy weight scale (docs/mapper.md, Matchers)
  double prior_weight = 1e-3;     // pull towards the odometry prior (keeps corridors well posed)
  double inlier_distance = 0.10;  // m, a point nearer than this to its match is an inlier
  double min_quality = 0.5;       // inlier share of the covered points below which a match is poor
  double min_overlap = 0.25;      // inlier share of all points below which a match is poor
  double max_correction = 0.5;    // m, a larger jump from the prior counts as a poor match
  int min_points = 30;            // fewer usable points: a poor match
  template <class V>
  void visit(V& v) {
    v("matcher", matcher, config::one_of(matcher_names()));
    v("max_iterations", max_iterations, config::in_range(1, 1000));
    v("max_correspondence", max_correspondence, config::in_range(0.01, 5.0));
    v("min_correspondence", min_correspondence, config::in_range(0.01, 5.0));
    v("point_to_point_iterations", point_to_point_iterations, config::in_range(0, 1000));
    v("robust_scale", robust_scale, config::in_range(0.001, 5.0));
    v("prior_weight", prior_weight, config::in_range(0.0, 1e6));
    v("inlier_distance", inlier_distance, config::in_range(0.001, 5.0));
    v("min_quality", min_quality, config::in_range(0.0, 1.0));
    v("min_overlap", min_overlap, config::in_range(0.0, 1.0));
    v("max_correction", max_correction, config::in_range(0.01, 100.0));
    v("min_points", min_points, config::in_range(3, 100000));
  }
};

// Correlative search over a wider window, tried after each poor match (then ICP from its best).
struct RecoveryConfig {
  bool enabled = true;
  double window_xy = 0.5;      // m, half-width
  double window_theta = 0.35;  // rad, half-width
  double step_xy = 0.05;       // m
  double step_theta = 0.02;    // rad
  int points = 120;            // scan points used for the search
  double min_overlap = 0.5;    // a jump is a big claim: more of the scan must fit than usual
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("min_overlap", min_overlap, config::in_range(0.0, 1.0));
    v("window_xy", window_xy, config::in_range(0.0, 10.0));
    v("window_theta", window_theta, config::in_range(0.0, 3.2));
    v("step_xy", step_xy, config::in_range(0.005, 1.0));
    v("step_theta", step_theta, config::in_range(0.001, 1.0));
    v("points", points, config::in_range(10, 100000));
  }
};

// Correlative search around the prior before every match (docs/mapper.md, "The prior
// search"): ICP from the search's best pose competes with ICP from the prior, so a prior off by
// more than ICP's basin (a wheel slip, a turn a stalled odometry missed) does not lead into a
// wrong local fit. Off for the thesis's icp; the graph mapper's front end always has it on.
// The window grows with the odometry step (or, while the odometry stands, with the last
// matched step).
struct PriorSearchConfig {
  bool enabled = false;
  double window_xy = 0.1;  // m, half-width for no motion
  double window_xy_per_m = 0.1;
  double window_xy_max = 0.3;
  double window_theta = 0.1;  // rad
  double window_theta_per_rad = 0.3;
  double window_theta_per_m = 0.1;
  double window_theta_max = 0.6;
  double step_xy = 0.1;      // m; ICP refines from the best
  double step_theta = 0.02;  // rad
  int points = 60;           // scan points the search scores
  // The search's match replaces the prior's only when its inlier share is at least
  // min_overlap (another basin is a big claim, as for recovery) and larger by min_gain.
  double min_overlap = 0.5;
  double min_gain = 0.1;
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("window_xy", window_xy, config::in_range(0.0, 10.0));
    v("window_xy_per_m", window_xy_per_m, config::in_range(0.0, 10.0));
    v("window_xy_max", window_xy_max, config::in_range(0.0, 10.0));
    v("window_theta", window_theta, config::in_range(0.0, 3.2));
    v("window_theta_per_rad", window_theta_per_rad, config::in_range(0.0, 10.0));
    v("window_theta_per_m", window_theta_per_m, config::in_range(0.0, 10.0));
    v("window_theta_max", window_theta_max, config::in_range(0.0, 3.2));
    v("step_xy", step_xy, config::in_range(0.005, 1.0));
    v("step_theta", step_theta, config::in_range(0.001, 1.0));
    v("points", points, config::in_range(10, 100000));
    v("min_overlap", min_overlap, config::in_range(0.0, 1.0));
    v("min_gain", min_gain, config::in_range(0.0, 1.0));
  }
};

struct PrefilterConfig {
  double voxel = 0.0;           // m, voxel grid leaf; 0 = off
  double outlier_radius = 0.0;  // m, radius outlier removal; 0 = off
  int outlier_min_neighbours = 2;
  template <class V>
  void visit(V& v) {
    v("voxel", voxel, config::in_range(0.0, 10.0));
    v("outlier_radius", outlier_radius, config::in_range(0.0, 10.0));
    v("outlier_min_neighbours", outlier_min_neighbours, config::in_range(1, 1000));
  }
};

// The graph mapper (--method graph): submaps, loop closure, pose-graph optimisation
// (docs/mapper.md, "Submaps and loop closure").
struct GraphConfig {
  // A submap is finished after this many scans or this much path, whichever comes first; the
  // next one starts at half of either, so every scan is in two submaps.
  int submap_scans = 40;
  double submap_length = 10.0;  // m
  int local_map_scans = 60;     // the front end matches against the last this many scans
  // A motion filter, off by default (insert_distance 0): a matched scan goes into the submaps
  // and the local map (it is "inserted") only once the robot has moved this far, turned this
  // much or this long has passed since the last one inserted; the others stay graph nodes,
  // without points. Cartographer's 0.2 m / 1° / 5 s keep a robot standing or creeping at 10 Hz
  // from filling a submap every few seconds, but tore a real log's map (docs/mapper.md).
  double insert_distance = 0.0;      // m; 0 inserts every matched scan
  double insert_angle = 0.0175;      // rad (1°)
  double insert_period = 5.0;        // s
  double loop_spacing = 0.5;         // m of path between scans searched for loops
  double loop_search_radius = 15.0;  // m, finished submaps whose centre is nearer are searched
  int loop_candidates = 3;           // ... the nearest this many of them
  // The search window grows with the path driven since the last loop closure (or since the
  // submap was finished, when that is shorter): min + per_m * path, at most max.
  double loop_window_xy = 0.5;  // m, half-width at no path
  double loop_window_xy_per_m = 0.05;
  double loop_window_xy_max = 6.0;
  double loop_window_theta = 0.15;  // rad
  double loop_window_theta_per_m = 0.01;
  double loop_window_theta_max = 1.0;
  int loop_levels = 6;                // branch-and-bound grid levels (the coarsest 2^5 cells)
  double loop_grid_resolution = 0.1;  // m, the search grid's cells (ICP refines to the map's)
  double loop_grid_reach = 12.0;      // m, the grid holds the walls this near the submap's scans
  double loop_score_sigma = 0.05;     // m, the search grid's score falls off over this
  int loop_points = 200;              // scan points the search scores
  double loop_min_score = 0.6;        // mean point score a candidate needs
  double loop_min_overlap = 0.6;      // inlier share of the scan after ICP refinement
  double loop_max_refinement = 0.3;   // m, ICP moving the found pose further rejects it
  // Constraint uncertainties (1 sigma): a scan matched into its submap, a scan that was not
  // (the odometry prior stood), and a loop closure.
  double match_sigma_xy = 0.02;     // m
  double match_sigma_theta = 0.01;  // rad
  double poor_sigma_xy = 0.3;
  double poor_sigma_theta = 0.1;
  double loop_sigma_xy = 0.05;
  double loop_sigma_theta = 0.02;
  double huber_scale = 3.0;  // sigmas: a loop constraint pulls linearly beyond (Huber)
  int optimise_every = 10;   // scans between optimisations while new loops wait
  // Scans after its start at which a solve's result is applied (waiting for it if need be): the
  // time the background thread has, counted in scans so that results do not depend on speed.
  int optimise_lag = 10;
  // m: the live map (the service's) is redrawn after a solve that moved a drawn scan's points by
  // more than this; smaller corrections leave it as drawn. Two cells of the default map.
  double redraw_tolerance = 0.1;
  // A redraw of n scans, in the background, is applied n / redraw_rate scans after it started
  // (the time it has, counted in scans, so results do not depend on speed): the background
  // thread must draw redraw_rate scans in the time one scan takes to come.
  double redraw_rate = 5.0;
  // A loop whose squared whitened residual at the current poses is below this (its expected
  // value, 3 dof, when the map already agrees with it) is kept for later solves but calls for
  // none of its own.
  double loop_solve_chi2 = 3.0;
  template <class V>
  void visit(V& v) {
    v("submap_scans", submap_scans, config::in_range(2, 100000));
    v("submap_length", submap_length, config::in_range(0.1, 10000.0));
    v("local_map_scans", local_map_scans, config::in_range(1, 100000));
    v("insert_distance", insert_distance, config::in_range(0.0, 100.0));
    v("insert_angle", insert_angle, config::in_range(0.0, 3.2));
    v("insert_period", insert_period, config::in_range(0.0, 1e6));
    v("loop_spacing", loop_spacing, config::in_range(0.0, 1000.0));
    v("loop_search_radius", loop_search_radius, config::in_range(0.0, 1000.0));
    v("loop_candidates", loop_candidates, config::in_range(1, 1000));
    v("loop_window_xy", loop_window_xy, config::in_range(0.0, 100.0));
    v("loop_window_xy_per_m", loop_window_xy_per_m, config::in_range(0.0, 10.0));
    v("loop_window_xy_max", loop_window_xy_max, config::in_range(0.0, 100.0));
    v("loop_window_theta", loop_window_theta, config::in_range(0.0, 3.2));
    v("loop_window_theta_per_m", loop_window_theta_per_m, config::in_range(0.0, 1.0));
    v("loop_window_theta_max", loop_window_theta_max, config::in_range(0.0, 3.2));
    v("loop_levels", loop_levels, config::in_range(1, 12));
    v("loop_grid_resolution", loop_grid_resolution, config::in_range(0.005, 2.0));
    v("loop_grid_reach", loop_grid_reach, config::in_range(0.1, 1000.0));
    v("loop_score_sigma", loop_score_sigma, config::in_range(0.001, 1.0));
    v("loop_points", loop_points, config::in_range(10, 100000));
    v("loop_min_score", loop_min_score, config::in_range(0.0, 1.0));
    v("loop_min_overlap", loop_min_overlap, config::in_range(0.0, 1.0));
    v("loop_max_refinement", loop_max_refinement, config::in_range(0.0, 10.0));
    v("match_sigma_xy", match_sigma_xy, config::in_range(1e-6, 100.0));
    v("match_sigma_theta", match_sigma_theta, config::in_range(1e-6, 10.0));
    v("poor_sigma_xy", poor_sigma_xy, config::in_range(1e-6, 100.0));
    v("poor_sigma_theta", poor_sigma_theta, config::in_range(1e-6, 10.0));
    v("loop_sigma_xy", loop_sigma_xy, config::in_range(1e-6, 100.0));
    v("loop_sigma_theta", loop_sigma_theta, config::in_range(1e-6, 10.0));
    v("huber_scale", huber_scale, config::in_range(0.01, 100.0));
    v("optimise_every", optimise_every, config::in_range(1, 100000));
    v("optimise_lag", optimise_lag, config::in_range(1, 100000));
    v("redraw_tolerance", redraw_tolerance, config::in_range(0.0, 100.0));
    v("redraw_rate", redraw_rate, config::in_range(0.01, 1e6));
    v("loop_solve_chi2", loop_solve_chi2, config::in_range(0.0, 1e6));
  }
};

struct MapperConfig {
  MapConfig map;
  MatchConfig match;
  RecoveryConfig recovery;
  PriorSearchConfig search;
  PrefilterConfig prefilter;
  GraphConfig graph;             // the graph mapper only
  GmappingConfig gmapping;       // the gmapping filter only
  HectorConfig hector;           // the hector matcher only
  int lost_after = 5;            // poor matches in a row before the status is lost
  bool update_map = true;        // false: localise in a loaded map without changing it
  bool deskew = true;            // move each sample to the scan's start time with odometry
  double range_min = 0.15;       // m, closer samples are dropped (the robot's own body)
  double range_max = 25.0;       // m
  double odometry_buffer = 5.0;  // s of odometry kept for interpolation
  // An odometry step between two scans faster than this (wrapped encoder counters, a driver
  // restart, a bad message) is not used as a prior: the scan is matched from the last pose.
  // About 5x what the robots driven here reach.
  double max_odometry_speed = 5.0;       // m/s
  double max_odometry_turn_rate = 10.0;  // rad/s
  // Scans closer in time than this (repeated or jittery timestamps, also a scan stamped up to
  // this much before the last) are judged as this far apart.
  double odometry_min_dt = 0.2;  // s
  // Odometry that stalls (stands still for a few scans while the robot moves) and then catches
  // up (the whole motion in one step): while it stands, each scan is matched from the last
  // pose; the catch-up step is then applied to the pose of the last scan at which the odometry
  // moved, not to the last pose, which the matcher already moved. Off for the thesis's icp; the
  // graph mapper's front end always has it on.
  bool stall_aware_prior = false;
  // The robot's pose in the map frame at the first scan of a new map (e.g. a simulator's start,
  // so the map is in world coordinates); empty = the map frame is the odometry frame.
  std::vector<double> initial_pose = {};
  Pose2 initial() const {
    return initial_pose.size() == 3 ? Pose2(initial_pose[0], initial_pose[1], initial_pose[2])
                                    : Pose2();
  }
  template <class V>
  void visit(V& v) {
    v.section("map", map);
    v.section("match", match);
    v.section("recovery", recovery);
    v.section("search", search);
    v.section("prefilter", prefilter);
    v.section("graph", graph);
    v.section("gmapping", gmapping);
    v.section("hector", hector);
    v("lost_after", lost_after, config::in_range(1, 10000));
    v("update_map", update_map);
    v("deskew", deskew);
    v("range_min", range_min, config::in_range(0.0, 100.0));
    v("range_max", range_max, config::in_range(0.1, 1000.0));
    v("odometry_buffer", odometry_buffer, config::in_range(0.1, 600.0));
    v("max_odometry_speed", max_odometry_speed, config::in_range(0.01, 1000.0));
    v("max_odometry_turn_rate", max_odometry_turn_rate, config::in_range(0.01, 1000.0));
    v("odometry_min_dt", odometry_min_dt, config::in_range(0.0, 10.0));
    v("stall_aware_prior", stall_aware_prior);
    v("initial_pose", initial_pose, [](const std::vector<double>& p) {
      return p.empty() || p.size() == 3 ? std::string{}
                                        : std::string("must be [x, y, theta] or empty");
    });
  }
};

}  // namespace slamnav::mapper
