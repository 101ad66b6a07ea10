// The cost matrix (thesis Figure 3.6), A* optimality, unreachable goals, doorways, the
// 2 m replanning rule and exploration of a closed room.
#include <gtest/gtest.h>

#include <algorithm>

#include <queue>
#include <random>

#include "planner/frontiers.hpp"
#include "planner/grid_planner.hpp"
#include "planner/navigator.hpp"
#include "sim/world.hpp"

namespace slamnav::planner {
namespace {

OccupancyMap empty_map(int w, int h, uint8_t fill = kCellFree) {
  return OccupancyMap(GridGeometry(0.05, {0.0, 0.0}, w, h), fill);
}
Eigen::Vector2d center(const OccupancyMap& m, int c, int r) {
  return m.geometry().cell_center({c, r});
}

TEST(CostMap, MatchesFigureThreeSixForSevenBySeven) {
  // One blocked cell: ceil(7/2)^2 - d^2 = 16 - d^2 in its 7 x 7 window, 0 below zero and outside.
  OccupancyMap map = empty_map(11, 11);
  map.at({5, 5}) = kCellOccupied;
  CostMap cost(7);
  cost.compute(map);
  const int expected[7][7] = {{0, 3, 6, 7, 6, 3, 0},      {3, 8, 11, 12, 11, 8, 3},
                              {6, 11, 14, 15, 14, 11, 6}, {7, 12, 15, 16, 15, 12, 7},
                              {6, 11, 14, 15, 14, 11, 6}, {3, 8, 11, 12, 11, 8, 3},
                              {0, 3, 6, 7, 6, 3, 0}};
  for (int r = 0; r < 7; ++r) {
    for (int c = 0; c < 7; ++c) EXPECT_EQ(cost.at(2 + c, 2 + r), expected[r][c]) << c << "," << r;
  }
  EXPECT_EQ(cost.at(1, 5), 0);  // outside the window
  // Two cells combine by maximum, not sum.
  map.at({6, 5}) = kCellOccupied;
  cost.compute(map);
  EXPECT_EQ(cost.at(5, 5), 16);
  EXPECT_EQ(cost.at(5, 7), 12);  // max(16 - 4, 16 - 5), not 12 + 11
}

TEST(CostMap, IncrementalUpdateEqualsAFullRecompute) {
  std::mt19937 rng(4);
  OccupancyMap map = empty_map(80, 60);
  std::uniform_int_distribution<int> cx(0, 79), cy(0, 59);
  for (int i = 0; i < 150; ++i) map.at({cx(rng), cy(rng)}) = kCellOccupied;
  CostMap inc(9), full(9);
  inc.compute(map);
  for (int i = 0; i < 20; ++i) {
    const Cell c{cx(rng), cy(rng)};
    map.at(c) = map.at(c) == kCellOccupied ? kCellFree : kCellOccupied;
    inc.update(map, c.col, c.row, c.col, c.row);
  }
  full.compute(map);
  for (int r = 0; r < 60; ++r) {
    for (int c = 0; c < 80; ++c) ASSERT_EQ(inc.at(c, r), full.at(c, r)) << c << "," << r;
  }
}

// Dijkstra with the same moves and costs, for comparison.
double dijkstra(const PlanningGrid& grid, const Cell& s, const Cell& t) {
  const auto& g = grid.map().geometry();
  std::vector<double> d(g.cell_count(), INFINITY);
  using E = std::pair<double, size_t>;
  std::priority_queue<E, std::vector<E>, std::greater<>> q;
  d[g.index(s)] = 0;
  q.push({0, g.index(s)});
  while (!q.empty()) {
    const auto [dist, i] = q.top();
    q.pop();
    if (dist > d[i]) continue;
    const Cell c = g.cell_of_index(i);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const Cell n{c.col + dc, c.row + dr};
        if ((dr == 0 && dc == 0) || !g.contains(n) || !grid.passable(n)) continue;
        if (dr != 0 && dc != 0 &&
            (!grid.passable({c.col + dc, c.row}) || !grid.passable({c.col, c.row + dr})))
          continue;
        const double nd = dist + ((dr != 0 && dc != 0) ? 1.41421356 : 1.0);
        if (nd < d[g.index(n)]) {
          d[g.index(n)] = nd;
          q.push({nd, g.index(n)});
        }
      }
    }
  }
  return d[g.index(t)];
}

TEST(AStar, CostEqualsDijkstrasOnRandomMaps) {
  std::mt19937 rng(9);
  PlannerConfig c;
  for (int trial = 0; trial < 20; ++trial) {
    OccupancyMap map = empty_map(40, 40);
    std::bernoulli_distribution wall(0.25);
    for (auto& v : map.cells()) v = wall(rng) ? kCellOccupied : kCellFree;
    map.at({0, 0}) = map.at({39, 39}) = kCellFree;
    PlanningGrid grid(c);
    grid.set_map(map);
    const double truth = dijkstra(grid, {0, 0}, {39, 39});
    const auto r = make_planner("astar", c)->plan(grid, center(map, 0, 0), center(map, 39, 39));
    if (!std::isfinite(truth)) {
      EXPECT_FALSE(r.found);
      continue;
    }
    ASSERT_TRUE(r.found);
    EXPECT_NEAR(r.cost, truth, 1e-3) << "trial " << trial;
  }
}

TEST(AStar, AnUnreachableGoalIsReportedWithoutASearch) {
  OccupancyMap map = empty_map(200, 200);
  for (int r = 0; r < 200; ++r) map.at({100, r}) = kCellOccupied;  // a wall from edge to edge
  PlannerConfig c;
  PlanningGrid grid(c);
  grid.set_map(map);
  for (const std::string name : {"astar", "astar_plus", "rrt_star", "phi_star"}) {
    const auto r = make_planner(name, c)->plan(grid, center(map, 10, 10), center(map, 190, 190));
    EXPECT_FALSE(r.found) << name;
    EXPECT_FALSE(r.reason.empty());
    EXPECT_EQ(r.expanded, 0u) << name;
  }
}

// A wall across a 4 m room with one doorway `door` wide, padded by the robot's 0.3 m radius.
OccupancyMap room_with_door(double door) {
  OccupancyMap map = empty_map(80, 80);
  const double half = door / 2.0;
  for (int r = 0; r < 80; ++r) {
    for (int c = 0; c < 80; ++c) {
      const Eigen::Vector2d p = center(map, c, r);
      const double to_wall = std::abs(p.x() - 2.0);
      const bool in_door = std::abs(p.y() - 2.0) < half;
      // Distance to the wall (a line x = 2 with a gap): padded within 0.3 m.
      double d = to_wall;
      if (in_door) d = std::hypot(to_wall, half - std::abs(p.y() - 2.0));
      if (d <= 0.3) map.at({c, r}) = kCellOccupied;
    }
  }
  return map;
}

TEST(AStarPlus, PassesASeventyCentimetreDoorwayAndKeepsClearOfWalls) {
  PlannerConfig c;
  for (const std::string name : {"astar", "astar_plus"}) {
    PlanningGrid grid(c);
    grid.set_map(room_with_door(0.7));
    const auto r = make_planner(name, c)->plan(grid, {0.5, 0.5}, {3.5, 3.5});
    EXPECT_TRUE(r.found) << name;
  }
  PlanningGrid narrow(c);
  narrow.set_map(room_with_door(0.55));  // narrower than the robot
  EXPECT_FALSE(make_planner("astar_plus", c)->plan(narrow, {0.5, 0.5}, {3.5, 3.5}).found);
  // In open space A*+ stays farther from the padding than A*.
  OccupancyMap open = empty_map(100, 40);
  for (int col = 0; col < 100; ++col) open.at({col, 10}) = kCellOccupied;
  PlanningGrid grid(c);
  grid.set_map(open);
  const auto plain =
      make_planner("astar", c)->plan(grid, center(open, 5, 12), center(open, 95, 12));
  const auto plus =
      make_planner("astar_plus", c)->plan(grid, center(open, 5, 12), center(open, 95, 12));
  ASSERT_TRUE(plain.found && plus.found);
  auto min_row_midway = [](const PlanResult& r) {
    int m = 1000;
    for (const auto& cell : r.cells) {
      if (cell.col >= 30 && cell.col <= 70) m = std::min(m, cell.row);
    }
    return m;
  };
  EXPECT_EQ(min_row_midway(plain), 12);  // A* goes straight, two cells off the padding
  EXPECT_GE(min_row_midway(plus), 14);   // A*+ keeps out of the cost (4 cells = 20 cm more)
}

// The simulated office as the pathing map: blocked within the robot's 0.3 m of any wall.
OccupancyMap office_pathing_map() {
  const auto world = sim::office_world();
  const auto [lo, hi] = world.bounds();
  OccupancyMap map(GridGeometry(0.05, lo, static_cast<int>((hi.x() - lo.x()) / 0.05),
                                static_cast<int>((hi.y() - lo.y()) / 0.05)),
                   kCellFree);
  for (size_t i = 0; i < map.cells().size(); ++i) {
    if (world.clearance(map.geometry().cell_center(map.geometry().cell_of_index(i))) <= 0.3)
      map[i] = kCellOccupied;
  }
  return map;
}

TEST(AStarPlus, TheCoarseGuideKeepsPathsNearTheOptimumWithFarFewerExpansions) {
  const OccupancyMap map = office_pathing_map();
  PlannerConfig exact_config, guided_config;
  exact_config.coarse_block = 0;
  guided_config.coarse_block = 4;
  PlanningGrid exact_grid(exact_config), guided_grid(guided_config);
  exact_grid.set_map(map);
  guided_grid.set_map(map);
  auto exact = make_planner("astar_plus", exact_config),
       guided = make_planner("astar_plus", guided_config);
  std::mt19937 rng(21);
  std::uniform_int_distribution<size_t> any(0, map.cells().size() - 1);
  size_t exact_expanded = 0, guided_expanded = 0;
  int compared = 0;
  while (compared < 10) {
    const Cell a = map.geometry().cell_of_index(any(rng)),
               b = map.geometry().cell_of_index(any(rng));
    if (map.at(a) != kCellFree || map.at(b) != kCellFree ||
        std::hypot(a.col - b.col, a.row - b.row) < 200)
      continue;
    const auto from = map.geometry().cell_center(a), to = map.geometry().cell_center(b);
    const auto e = exact->plan(exact_grid, from, to), g = guided->plan(guided_grid, from, to);
    ASSERT_EQ(e.found, g.found);
    if (!e.found) continue;
    ++compared;
    EXPECT_GE(g.cost, e.cost - 1e-3);  // exact A*+ is optimal
    EXPECT_LE(g.cost, 1.05 * e.cost) << "from " << from.transpose() << " to " << to.transpose();
    exact_expanded += e.expanded;
    guided_expanded += g.expanded;
  }
  EXPECT_LT(guided_expanded, exact_expanded / 3);
}

// Whether a world path stays on passable cells (sampled every quarter cell).
bool path_is_clear(const PlanningGrid& grid, const std::vector<Eigen::Vector2d>& path) {
  const auto& g = grid.map().geometry();
  for (size_t k = 1; k < path.size(); ++k) {
    const double len = (path[k] - path[k - 1]).norm();
    const int steps = std::max(1, static_cast<int>(len / (0.25 * g.resolution())));
    for (int i = 0; i <= steps; ++i) {
      const Cell c =
          g.world_to_cell(path[k - 1] + (path[k] - path[k - 1]) * (static_cast<double>(i) / steps));
      if (k == 1 && i == 0) continue;  // the start may stand in the padding
      if (!grid.passable(c)) return false;
    }
  }
  return true;
}

TEST(PhiStar, FindsAnyAnglePathsShorterThanGridPaths) {
  PlannerConfig c;
  c.cost_weight = 0.0;  // lengths only
  OccupancyMap map = empty_map(120, 120);
  for (int r = 30; r < 90; ++r) {
    for (int col = 50; col < 70; ++col) map.at({col, r}) = kCellOccupied;
  }
  PlanningGrid grid(c);
  grid.set_map(map);
  // In the open: the straight line.
  const auto open = make_planner("phi_star", c)->plan(grid, center(map, 5, 5), center(map, 40, 25));
  ASSERT_TRUE(open.found);
  EXPECT_EQ(open.path.size(), 2u);
  EXPECT_NEAR(open.length, (center(map, 5, 5) - center(map, 40, 25)).norm(), 1e-6);
  // Around the block: shorter than A*'s 8-connected path, and clear.
  const auto phi =
      make_planner("phi_star", c)->plan(grid, center(map, 20, 60), center(map, 100, 70));
  const auto astar =
      make_planner("astar", c)->plan(grid, center(map, 20, 60), center(map, 100, 70));
  ASSERT_TRUE(phi.found && astar.found);
  EXPECT_LT(phi.length, astar.length - 0.05);
  EXPECT_TRUE(path_is_clear(grid, phi.path));
}

TEST(PhiStar, RepairsItsTreeAfterAMapChangeWithFewerExpansionsThanANewSearch) {
  OccupancyMap map = office_pathing_map();
  PlannerConfig c;
  PlanningGrid grid(c);
  grid.set_map(map);
  auto incremental = make_planner("phi_star", c);
  Eigen::Vector2d robot(2.0, 2.0);
  const Eigen::Vector2d goal(28.0, 28.0);
  auto first = incremental->plan(grid, robot, goal);
  ASSERT_TRUE(first.found);
  size_t repaired = 0, fresh_expanded = 0;
  for (int change = 0; change < 4; ++change) {
    // The robot moves 1 m along its path; a 0.8 m blob appears on the path 3 m further on.
    const auto along = [&](double d) { return point_along(first.path, d); };
    robot = along(1.0);
    fill_disc(map, map.geometry().world_to_cell(along(4.0)), 8, kCellOccupied);
    grid.set_map(map);
    const auto again = incremental->plan(grid, robot, goal);
    const auto fresh = make_planner("phi_star", c)->plan(grid, robot, goal);
    ASSERT_TRUE(again.found && fresh.found) << "change " << change;
    EXPECT_TRUE(path_is_clear(grid, again.path)) << "change " << change;
    EXPECT_LE(again.cost, 1.05 * fresh.cost) << "change " << change;
    EXPECT_GE(again.cost, 0.95 * fresh.cost) << "change " << change;
    repaired += again.expanded;
    fresh_expanded += fresh.expanded;
    first = again;
  }
  EXPECT_LT(repaired, fresh_expanded / 2);
}

TEST(Frontiers, ASmallUnknownPocketIsPassedOverForALargeUnknownArea) {
  // Free 10 x 4 m; a 0.5 x 0.5 m unknown pocket 1 m from the robot; unknown beyond x = 8 m.
  OccupancyMap map = empty_map(200, 80);
  for (int r = 0; r < 80; ++r) {
    for (int c = 160; c < 200; ++c) map.at({c, r}) = kCellUnknown;
  }
  for (int r = 40; r < 50; ++r) {
    for (int c = 30; c < 40; ++c) map.at({c, r}) = kCellUnknown;
  }
  PlannerConfig pc;
  PlanningGrid grid(pc);
  grid.set_map(map);
  const Cell robot{10, 40};
  const auto any = nearest_frontier(grid, robot, 5, 1);
  ASSERT_TRUE(any);
  EXPECT_LT(any->col, 41) << "without an area limit the pocket is nearest";
  const auto worth = nearest_frontier(grid, robot, 5, 400);  // 1 m² at 5 cm cells
  ASSERT_TRUE(worth);
  EXPECT_GE(worth->col, 159) << "the pocket (100 cells) is passed over";
}

// A free 10 x 2 m corridor; the robot at (0.5, 1) is sent to (9.5, 1) and has its first plan.
class NavigatorDownACorridor : public ::testing::Test {
 protected:
  void SetUp() override {
    nav.on_map(map);
    nav.go_to(0, {9.5, 1.0});
    const auto first = nav.on_pose(0, Pose2(0.5, 1.0, 0.0));
    ASSERT_TRUE(first && first->found);
  }
  PlannerConfig pc;
  NavigatorConfig nc;
  Navigator nav{pc, nc};
  OccupancyMap map = empty_map(200, 40);
};

TEST_F(NavigatorDownACorridor, ReplansOnlyForABlockageWithinTwoMetres) {
  const Pose2 robot(0.5, 1.0, 0.0);
  // A blockage 5 m ahead: no replan.
  for (int r = 0; r < 40; ++r) map.at({110, r}) = r < 30 ? kCellOccupied : kCellFree;
  nav.on_map(map);
  EXPECT_FALSE(nav.on_pose(1'000'000, robot).has_value());
  EXPECT_EQ(nav.status().replans, 0);
  // One 1 m ahead: replanned around it.
  for (int r = 0; r < 30; ++r) map.at({30, r}) = kCellOccupied;
  nav.on_map(map);
  const auto again = nav.on_pose(2'000'000, robot);
  ASSERT_TRUE(again && again->found);
  EXPECT_EQ(nav.status().replans, 1);
}

TEST_F(NavigatorDownACorridor, ChecksTheTwoMetresAheadOfTheRobotNotOfThePathsStart) {
  // The robot drove 4 m along its path; a wall across it 1 m ahead (5 m past the path's start).
  const Pose2 robot(4.5, 1.0, 0.0);
  EXPECT_FALSE(nav.on_pose(1'000'000, robot).has_value());
  for (int r = 0; r < 30; ++r) map.at({110, r}) = kCellOccupied;
  nav.on_map(map);
  const auto again = nav.on_pose(2'000'000, robot);
  ASSERT_TRUE(again && again->found);
  EXPECT_EQ(nav.status().replans, 1);
  EXPECT_GT(again->points[1].y(), 1.0) << "round the wall's open end";
}

TEST_F(NavigatorDownACorridor, AStopClearsThePathAndAnUnreachableGoalFailsIt) {
  const Pose2 robot(0.5, 1.0, 0.0);
  nav.stop(1'000'000);
  const auto stopped = nav.on_pose(1'100'000, robot);
  ASSERT_TRUE(stopped);
  EXPECT_TRUE(stopped->cleared);
  EXPECT_FALSE(stopped->found);
  // A goal walled in: a plan was made and found nothing, which is not a stop.
  for (int r = 0; r < 40; ++r) map.at({150, r}) = kCellOccupied;
  nav.on_map(map);
  nav.go_to(2'000'000, {9.5, 1.0});
  const auto failed = nav.on_pose(2'100'000, robot);
  ASSERT_TRUE(failed);
  EXPECT_FALSE(failed->found);
  EXPECT_FALSE(failed->cleared);
}

TEST_F(NavigatorDownACorridor, WallFollowingClearsThePathAndEndsWhenTheControllerSaysSo) {
  const Pose2 robot(0.5, 1.0, 0.0);
  nav.wall_following_ended(true, "a lap from before");
  EXPECT_NE(nav.status().stage, Stage::kDone) << "no wall following: nothing ends";
  nav.follow_wall(1'000'000, "right");
  EXPECT_EQ(nav.status().stage, Stage::kWallFollowing);
  const auto cleared = nav.on_pose(1'100'000, robot);
  ASSERT_TRUE(cleared);
  EXPECT_TRUE(cleared->cleared) << "the controller steers; no path of the planner's";
  EXPECT_FALSE(nav.on_pose(3'000'000, robot)) << "and none planned while it does";
  nav.wall_following_ended(true, "lap closed: 36.9 m in 233 s");
  EXPECT_EQ(nav.status().stage, Stage::kDone);
  EXPECT_EQ(nav.status().goals_reached, 1);
  EXPECT_EQ(nav.status().detail, "lap closed: 36.9 m in 233 s");
}

TEST(Navigator, AGoalOrWaypointThatIsNotFiniteIsRefusedAndTheTaskGoesOn) {
  PlannerConfig pc;
  NavigatorConfig nc;
  Navigator nav(pc, nc);
  nav.on_map(empty_map(200, 40));
  nav.go_to(0, {9.5, 1.0});
  EXPECT_THROW(nav.go_to(1, {NAN, 1.0}), std::invalid_argument);
  EXPECT_THROW(nav.follow(2, {{1.0, 1.0}, {INFINITY, 0.0}}), std::invalid_argument);
  EXPECT_EQ(nav.status().stage, Stage::kDriving);
  const auto path = nav.on_pose(100'000, Pose2(0.5, 1.0, 0.0));
  ASSERT_TRUE(path && path->found);
  EXPECT_NEAR(path->goal.x(), 9.5, 1e-9) << "still driving to the first goal";
}

// A map larger than planner.max_map_cells is refused and the last map is kept.
TEST(Navigator, AMapLargerThanTheLimitIsRefusedAndTheLastOneKept) {
  PlannerConfig pc;
  pc.max_map_cells = 8000;
  Navigator nav(pc, NavigatorConfig{});
  nav.on_map(empty_map(200, 40));
  try {
    nav.on_map(empty_map(200, 41));
    FAIL() << "a map over the limit was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "pathing map: 200 x 41 cells, more than planner.max_map_cells (8000) allows");
  }
  nav.go_to(0, {9.5, 1.0});
  const auto path = nav.on_pose(100'000, Pose2(0.5, 1.0, 0.0));
  ASSERT_TRUE(path && path->found) << "planned on the map it kept";
}

TEST(Navigator, AnUnknownExplorationStrategyIsRefusedNamingTheKnownOnes) {
  Navigator nav(PlannerConfig{}, NavigatorConfig{});
  nav.on_map(empty_map(200, 40));
  nav.go_to(0, {9.5, 1.0});
  try {
    nav.explore(1, "spiral");
    FAIL() << "an unknown strategy was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown exploration strategy 'spiral' (frontier"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(nav.status().stage, Stage::kDriving);
}

TEST(Navigator, ACommandBeforeTheFirstMapPlansOnThePoseAfterIt) {
  PlannerConfig pc;
  NavigatorConfig nc;
  Navigator nav(pc, nc);
  const Pose2 robot(0.5, 1.0, 0.0);
  nav.go_to(0, {9.5, 1.0});
  EXPECT_FALSE(nav.on_pose(0, robot).has_value());  // no map yet
  nav.on_map(empty_map(200, 40));
  const auto path = nav.on_pose(100'000, robot);  // the next pose, well within replan_period
  ASSERT_TRUE(path && path->found);
  EXPECT_NEAR(nav.status().planning_delay, 0.1, 1e-9);
}

// The truth: a 3 x 2 m room; the robot sees 1.5 m around itself and drives 5 cm a step.
void explore_small_closed_room(const std::string& strategy,
                               const std::string& planner = "astar_plus") {
  SCOPED_TRACE(strategy + " " + planner);
  OccupancyMap truth = empty_map(80, 60, kCellUnknown);
  for (int r = 0; r < 60; ++r) {
    for (int c = 0; c < 80; ++c) {
      const Eigen::Vector2d p = center(truth, c, r);
      const bool inside = p.x() > 0.5 && p.x() < 3.5 && p.y() > 0.5 && p.y() < 2.5;
      const bool wall = !inside && p.x() > 0.45 && p.x() < 3.55 && p.y() > 0.45 && p.y() < 2.55;
      const double margin = std::min({p.x() - 0.5, 3.5 - p.x(), p.y() - 0.5, 2.5 - p.y()});
      if (inside) truth.at({c, r}) = margin <= 0.3 ? kCellOccupied : kCellFree;  // padded
      if (wall) truth.at({c, r}) = kCellOccupied;
    }
  }
  OccupancyMap seen = empty_map(80, 60, kCellUnknown);
  NavigatorConfig config;
  config.exploration = strategy;
  config.viewpoints.sensor_range = 1.5;  // the gain counts what this sensor sees
  PlannerConfig planner_config;
  planner_config.planner = planner;
  Navigator nav(planner_config, config);
  Pose2 robot(1.0, 1.0, 0.0);
  const Eigen::Vector2d start = robot.translation();
  nav.explore(0);
  std::vector<Eigen::Vector2d> path;
  for (int step = 0; step < 2000 && nav.status().stage != Stage::kDone; ++step) {
    for (size_t i = 0; i < seen.cells().size(); ++i) {
      if ((seen.geometry().cell_center(seen.geometry().cell_of_index(i)) - robot.translation())
              .norm() < 1.5)
        seen[i] = truth[i];
    }
    nav.on_map(seen);
    if (auto p = nav.on_pose(step * 100000, robot)) path = p->points;
    // Drive 5 cm along the path per step.
    if (path.size() >= 2) {
      const Eigen::Vector2d to = path[1] - robot.translation();
      if (to.norm() < 0.05) {
        path.erase(path.begin());
      } else {
        const Eigen::Vector2d next = robot.translation() + to.normalized() * 0.05;
        robot = Pose2(next.x(), next.y(), 0.0);
      }
    }
  }
  EXPECT_EQ(nav.status().stage, Stage::kDone) << nav.status().detail;
  EXPECT_LT((robot.translation() - start).norm(), 0.2);
  EXPECT_GE(nav.status().paths_planned, 2);
  // Every cell of the room's free interior was seen.
  for (size_t i = 0; i < truth.cells().size(); ++i) {
    if (truth[i] == kCellFree) {
      EXPECT_EQ(seen[i], kCellFree);
    }
  }
}

TEST(Navigator, ExploresASmallClosedRoomByFrontiersAndReturnsToTheStart) {
  explore_small_closed_room("frontier");
}

TEST(Navigator, ExploresASmallClosedRoomByViewpointGainAndReturnsToTheStart) {
  explore_small_closed_room("gain");
}

TEST(Navigator, ExploresASmallClosedRoomByGoalsOutsideTheMapAndReturnsToTheStart) {
  explore_small_closed_room("outside");
}

TEST(Navigator, ExploresASmallClosedRoomWithPhiStarReplanningIncrementally) {
  explore_small_closed_room("frontier", "phi_star");
}

// A known 2.5 x 1.6 m room whose only way on is a 0.5 m door at x = 2.5 into the unknown; with
// `person`, someone stands in the door.
OccupancyMap room_with_a_door(bool person) {
  OccupancyMap map = empty_map(100, 40, kCellUnknown);
  for (int r = 0; r < 40; ++r) {
    for (int c = 0; c < 100; ++c) {
      const Eigen::Vector2d p = center(map, c, r);
      const bool in_door = p.x() > 2.45 && p.x() < 2.75 && p.y() > 0.75 && p.y() < 1.25;
      const bool inside = p.x() > 0.3 && p.x() < 2.45 && p.y() > 0.3 && p.y() < 1.7;
      const bool wall = !inside && p.x() > 0.2 && p.x() < 2.55 && p.y() > 0.2 && p.y() < 1.8;
      if (inside) map.at({c, r}) = kCellFree;
      if (wall) map.at({c, r}) = kCellOccupied;
      if (in_door) map.at({c, r}) = person ? kCellOccupied : kCellFree;
    }
  }
  return map;
}

// The doorway tests' settings: `strategy`, a short sensor range for the small room.
NavigatorConfig door_config(const std::string& strategy) {
  NavigatorConfig config;
  config.exploration = strategy;
  config.viewpoints.sensor_range = 1.5;
  return config;
}

TEST(Navigator, APersonInTheOnlyDoorwayDoesNotEndTheExploration) {
  for (const std::string strategy : {"frontier", "gain", "outside"}) {
    SCOPED_TRACE(strategy);
    Navigator nav(PlannerConfig{}, door_config(strategy));
    const Pose2 robot(1.0, 1.0, 0.0);
    nav.explore(0);
    nav.on_map(room_with_a_door(true));
    int64_t t = 0;
    for (; t < 6'000'000; t += 500'000) {
      const auto out = nav.on_pose(t, robot);
      ASSERT_FALSE(out && out->found) << "at the start it stands, at " << t * 1e-6 << " s";
      ASSERT_EQ(nav.status().stage, Stage::kExploring) << "at " << t * 1e-6 << " s";
    }
    EXPECT_NE(nav.status().detail.find("still looking"), std::string::npos) << nav.status().detail;
    nav.on_map(room_with_a_door(false));  // they walked on
    const auto path = nav.on_pose(t, robot);
    ASSERT_TRUE(path && path->found) << nav.status().detail;
    EXPECT_TRUE(std::any_of(path->points.begin(), path->points.end(), [](const Eigen::Vector2d& p) {
      return p.x() > 2.45;
    })) << "through the door";
    EXPECT_EQ(nav.status().stage, Stage::kExploring);
  }
}

TEST(Navigator, WithNoTargetReachableTheRobotHeadsBackAtOnceAndTheAreaClosesAfterClosedAfter) {
  for (const std::string strategy : {"frontier", "gain", "outside"}) {
    SCOPED_TRACE(strategy);
    NavigatorConfig config = door_config(strategy);
    config.closed_after = 4.0;
    Navigator nav(PlannerConfig{}, config);
    const Eigen::Vector2d start(0.6, 1.0);
    nav.explore(0);
    nav.on_map(room_with_a_door(false));
    ASSERT_TRUE(nav.on_pose(0, Pose2(start.x(), start.y(), 0.0)));
    nav.on_map(room_with_a_door(true));  // on the way to the door, someone steps into it
    const auto back = nav.on_pose(500'000, Pose2(2.0, 1.0, 0.0));
    ASSERT_TRUE(back && back->found) << nav.status().detail;
    EXPECT_LT((back->points.back() - start).norm(), 0.1) << "the path leads to the start";
    EXPECT_EQ(nav.status().stage, Stage::kExploring) << "still looking";
    int64_t t = 500'000;
    for (; t < 4'500'000; t += 500'000) {
      nav.on_pose(t, Pose2(1.3, 1.0, 0.0));
      ASSERT_EQ(nav.status().stage, Stage::kExploring) << "at " << t * 1e-6 << " s";
    }
    nav.on_pose(t, Pose2(1.0, 1.0, 0.0));
    EXPECT_EQ(nav.status().stage, Stage::kReturning) << nav.status().detail;
    nav.on_pose(t + 500'000, Pose2(start.x(), start.y(), 0.0));
    EXPECT_EQ(nav.status().stage, Stage::kDone) << nav.status().detail;
  }
}

TEST(Navigator, AWayOnBlockedForLongerThanClosedAfterEndsTheExploration) {
  NavigatorConfig config;
  config.closed_after = 4.0;
  Navigator nav(PlannerConfig{}, config);
  const Pose2 robot(1.0, 1.0, 0.0);
  nav.explore(0);
  nav.on_map(room_with_a_door(true));
  for (int64_t t = 0; t <= 3'500'000; t += 500'000) {
    nav.on_pose(t, robot);
    EXPECT_EQ(nav.status().stage, Stage::kExploring) << "at " << t * 1e-6 << " s";
  }
  nav.on_pose(4'000'000, robot);
  EXPECT_EQ(nav.status().stage, Stage::kReturning) << nav.status().detail;
}

}  // namespace
}  // namespace slamnav::planner
