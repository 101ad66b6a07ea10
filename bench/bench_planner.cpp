// Planning costs on the simulated office's pathing map (as the mapper makes it from the whole
// office): the cost map in full and after one scan's change, and A*, A*+ and RRT* between four
// pairs of points spread like the thesis's Table 4.1 (far, mid, near, unreachable).
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "bench_support.hpp"
#include "mapper/scan_map.hpp"
#include "planner/grid_planner.hpp"
#include "planner/viewpoints.hpp"
#include "sim/world.hpp"
#include "slamnav/common/process_stats.hpp"

namespace {

using namespace slamnav;

OccupancyMap office_pathing_map() {
  const auto world = sim::office_world();
  mapper::ScanMap map{mapper::MapConfig{}};
  const auto [lo, hi] = world.bounds();
  for (double x = lo.x() + 0.5; x < hi.x(); x += 1.0) {
    for (double y = lo.y() + 0.5; y < hi.y(); y += 1.0) {
      if (world.clearance({x, y}) < 0.4) continue;
      std::vector<Eigen::Vector2d> points;
      for (int i = 0; i < 650; ++i) {
        const double a = 2.0 * M_PI * i / 650;
        if (const auto r = world.cast({x, y}, a, 25.0))
          points.emplace_back(x + *r * std::cos(a), y + *r * std::sin(a));
      }
      for (int k = 0; k < 5; ++k) map.integrate({x, y}, points, true);  // five looks: obstacles
    }
  }
  return map.pathing_map();
}

// A grid of the map, for a first plan that allocates the planner's search arrays.
const planner::PlanningGrid& grid_for_warmup(const OccupancyMap& map,
                                             const planner::PlannerConfig& config) {
  static planner::PlanningGrid grid(config);
  grid.set_map(map);
  return grid;
}

double time_ms(const std::function<void()>& f, int repeat) {
  double best = 1e9;
  for (int i = 0; i < repeat; ++i) {
    const int64_t t0 = monotonic_us();
    f();
    best = std::min(best, static_cast<double>(monotonic_us() - t0) / 1e3);
  }
  return best;
}

}  // namespace

int main() {
  const OccupancyMap pathing = office_pathing_map();
  size_t blocked = 0;
  for (const auto v : pathing.cells()) blocked += v == kCellOccupied;
  std::printf("office pathing map: %d x %d cells, %zu blocked\n", pathing.geometry().width(),
              pathing.geometry().height(), blocked);

  planner::CostMap cost(7);
  const double full = time_ms([&] { cost.compute(pathing); }, 5);
  // One scan's change: a person (0.4 m) appears in the corridor; its padded blob is ~1 x 1 m.
  OccupancyMap changed = pathing;
  const Cell at = pathing.geometry().world_to_cell({12.0, 15.0});
  fill_disc(changed, at, 10, kCellOccupied);
  const double update = time_ms(
      [&] { cost.update(changed, at.col - 10, at.row - 10, at.col + 10, at.row + 10); }, 20);
  std::printf("cost map: full %.3f ms, update after one scan %.3f ms\n", full, update);
  slamnav::bench::report_figure("planner.costmap_full_ms", full, "ms");
  slamnav::bench::report_figure("planner.costmap_update_ms", update, "ms");
  slamnav::bench::report_figure("planner.pathing_blocked_cells", static_cast<double>(blocked),
                                "cells");

  planner::PlannerConfig config;
  config.unknown_passable = false;  // the driving stage: known free space only
  if (const char* w = std::getenv("SLAMNAV_HEURISTIC_WEIGHT"))
    config.heuristic_weight = std::atof(w);
  if (const char* b = std::getenv("SLAMNAV_COARSE_BLOCK")) config.coarse_block = std::atoi(b);
  if (const char* n = std::getenv("SLAMNAV_RRT_ITERATIONS")) config.rrt_iterations = std::atoi(n);
  if (const char* st = std::getenv("SLAMNAV_RRT_STEP")) config.rrt_step = std::atof(st);
  if (const char* rr = std::getenv("SLAMNAV_RRT_RADIUS")) config.rrt_radius = std::atof(rr);
  struct Pair {
    const char* name;
    Eigen::Vector2d from, to;
  };
  const std::vector<Pair> pairs = {
      {"far", {2.0, 2.0}, {28.0, 28.0}},
      {"mid", {2.0, 15.0}, {20.0, 5.0}},
      {"near", {5.0, 15.0}, {7.0, 14.0}},
      {"unreachable", {2.0, 15.0}, {2.3, 3.4}}};  // inside a desk: never seen
  std::printf("\n%-12s %-16s %9s %9s %8s %s\n", "pair", "planner", "ms", "length_m", "expanded",
              "result");
  planner::PlannerConfig exact = config;
  exact.coarse_block = 0;  // A*+ with the octile heuristic alone: optimal, the reference
  struct Variant {
    const char* label;
    std::string planner;
    const planner::PlannerConfig& config;
    const char* figure;
  };
  const std::vector<Variant> variants = {
      {"astar", "astar", config, "planner.astar_ms_max"},
      {"astar_plus", "astar_plus", config, "planner.astar_plus_ms_max"},
      {"astar_plus_exact", "astar_plus", exact, "planner.astar_plus_exact_ms_max"},
      {"rrt_star", "rrt_star", config, "planner.rrt_star_ms_max"},
      {"phi_star", "phi_star", config, "planner.phi_star_ms_max"}};
  for (const auto& v : variants) {
    auto p = planner::make_planner(v.planner, v.config);
    planner::PlanningGrid grid(v.config);
    grid.set_map(pathing);
    double worst = 0.0;
    for (const auto& pair : pairs) {
      planner::PlanResult r;
      const double ms = time_ms([&] { r = p->plan(grid, pair.from, pair.to); },
                                v.planner == "rrt_star" || v.planner == "phi_star" ? 1 : 5);
      worst = std::max(worst, ms);
      std::printf("%-12s %-16s %9.3f %9.2f %8zu %s\n", pair.name, v.label, ms, r.length, r.expanded,
                  r.found ? "path" : r.reason.c_str());
    }
    slamnav::bench::report_figure(v.figure, worst, "ms");
  }
  // The guide's block table is built once per map, by the first A*+ plan on it: that plan's time.
  {
    auto p = planner::make_planner("astar_plus", config);
    p->plan(grid_for_warmup(pathing, config), pairs[2].from,
            pairs[2].to);  // the search arrays, allocated once
    planner::PlanningGrid fresh(config);
    fresh.set_map(pathing);
    const int64_t t0 = monotonic_us();
    p->plan(fresh, pairs[0].from, pairs[0].to);
    const double first = static_cast<double>(monotonic_us() - t0) / 1e3;
    std::printf("first far A*+ plan on a new map (builds the block table): %.3f ms\n", first);
    slamnav::bench::report_figure("planner.astar_plus_first_plan_ms", first, "ms");
  }
  // Phi*'s point: a replan after one scan's change reuses its tree. The robot has driven 1 m of
  // the far path and a 0.8 m blob appears on it 3 m ahead.
  {
    auto phi = planner::make_planner("phi_star", config);
    planner::PlanningGrid grid(config);
    grid.set_map(pathing);
    const auto first = phi->plan(grid, pairs[0].from, pairs[0].to);
    const auto along = [&](double d) { return planner::point_along(first.path, d); };
    OccupancyMap with_blob = pathing;
    fill_disc(with_blob, pathing.geometry().world_to_cell(along(4.0)), 8, kCellOccupied);
    grid.set_map(with_blob);
    planner::PlanResult again, fresh;
    const double replan = time_ms([&] { again = phi->plan(grid, along(1.0), pairs[0].to); }, 1);
    const double scratch = time_ms(
        [&] {
          fresh = planner::make_planner("phi_star", config)->plan(grid, along(1.0), pairs[0].to);
        },
        1);
    std::printf(
        "phi_star replan after a blockage: %.3f ms, %zu expanded, %.2f m (a new search: %.3f ms, "
        "%zu expanded, %.2f m)\n",
        replan, again.expanded, again.length, scratch, fresh.expanded, fresh.length);
    slamnav::bench::report_figure("planner.phi_star_replan_ms", replan, "ms");
  }
  // The "gain" exploration's choice on a half-explored office: the two north-east rooms unseen,
  // the robot at the corridor's west end.
  {
    OccupancyMap half = pathing;
    const GridGeometry& g = half.geometry();
    for (int r = 0; r < g.height(); ++r) {
      for (int c = 0; c < g.width(); ++c) {
        const Eigen::Vector2d p = g.cell_center({c, r});
        if (p.x() > 15.2 && p.y() > 16.7) half.at({c, r}) = kCellUnknown;
      }
    }
    planner::PlanningGrid grid(config);
    grid.set_map(half);
    const Cell robot = g.world_to_cell({2.0, 15.0});
    const planner::ViewpointConfig vc;
    planner::ViewpointChoice pruned, all;
    const double ms = time_ms([&] { pruned = planner::choose_viewpoint(grid, robot, vc); }, 3);
    const double every = time_ms(
        [&] {
          all = planner::choose_viewpoint(grid, robot, vc, {}, 10, std::nullopt,
                                          planner::ViewpointSearch::kExhaustive);
        },
        1);
    std::printf(
        "gain viewpoint choice: %.1f ms over %d candidates (casting every one: %.1f ms), best "
        "%.1f m² %.1f m away\n",
        ms, pruned.candidates, every, pruned.best ? pruned.best->gain : 0.0,
        pruned.best ? pruned.best->path : 0.0);
    slamnav::bench::report_figure("planner.viewpoint_choice_ms", ms, "ms");
  }
  return 0;
}
