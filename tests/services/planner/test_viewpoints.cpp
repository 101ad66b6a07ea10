// The "gain" exploration's pieces: the visible unknown area against its geometry, the free-space
// distances against a breadth-first oracle, and the choice of a viewpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <random>

#include "planner/viewpoints.hpp"

namespace slamnav::planner {
namespace {

OccupancyMap filled(int w, int h, uint8_t fill) {
  return OccupancyMap(GridGeometry(0.05, {0.0, 0.0}, w, h), fill);
}
void fill_box(OccupancyMap& m, int c0, int r0, int c1, int r1, uint8_t v) {
  for (int r = r0; r < r1; ++r) {
    for (int c = c0; c < c1; ++c) m.at({c, r}) = v;
  }
}

TEST(VisibleUnknownArea, IsTheDiscInTheOpenAndStopsAtWalls) {
  OccupancyMap m = filled(400, 400, kCellUnknown);
  ViewpointConfig config;
  config.sensor_range = 4.0;
  config.rays = 360;
  const Cell centre{200, 200};
  m.at(centre) = kCellFree;
  const double disc = M_PI * 4.0 * 4.0;
  EXPECT_NEAR(visible_unknown_area(m, centre, config), disc, 0.03 * disc);
  // A closed ring of wall at 2 m: only the disc inside it is seen.
  for (int r = 0; r < 400; ++r) {
    for (int c = 0; c < 400; ++c) {
      const double d = std::hypot(c - 200, r - 200) * 0.05;
      if (d >= 2.0 && d < 2.15) m.at({c, r}) = kCellOccupied;
    }
  }
  const double inner = M_PI * 2.0 * 2.0;
  EXPECT_NEAR(visible_unknown_area(m, centre, config), inner, 0.05 * inner);
  // Known free cells count nothing, nor do one-cell gaps between far rays.
  fill_box(m, 0, 0, 400, 400, kCellFree);
  EXPECT_EQ(visible_unknown_area(m, centre, config), 0.0);
  for (int r = 0; r < 400; r += 3) {
    for (int c = 0; c < 400; ++c) m.at({c, r}) = kCellUnknown;  // lines of unknown, one cell wide
  }
  EXPECT_EQ(visible_unknown_area(m, centre, config), 0.0);
}

// Breadth-first distances in steps (4-connected) bound the 8-connected path from above, and
// the chessboard distance from below.
TEST(FreeSpaceDistances, LieBetweenTheChessboardAndTheFourConnectedOracleOnRandomMaps) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    OccupancyMap m = filled(60, 50, kCellFree);
    std::uniform_int_distribution<int> col(0, 59), row(0, 49), kind(0, 9);
    for (int i = 0; i < 600; ++i) {
      const int k = kind(rng);
      m.at({col(rng), row(rng)}) = k < 6 ? kCellOccupied : kCellUnknown;
    }
    const Cell robot{30, 25};
    m.at(robot) = kCellFree;
    PlannerConfig pc;
    pc.robot_radius = 0.0;  // no padding allowance: free cells only
    PlanningGrid grid(pc);
    grid.set_map(m);
    const auto dist = free_space_distances(grid, robot);
    const GridGeometry& g = m.geometry();
    std::vector<int> steps(g.cell_count(), -1);
    std::deque<Cell> queue = {robot};
    steps[g.index(robot)] = 0;
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      for (const Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
        const Cell n{c.col + d.col, c.row + d.row};
        if (!g.contains(n) || m.at(n) != kCellFree || steps[g.index(n)] >= 0) continue;
        steps[g.index(n)] = steps[g.index(c)] + 1;
        queue.push_back(n);
      }
    }
    for (size_t i = 0; i < g.cell_count(); ++i) {
      const Cell c = g.cell_of_index(i);
      if (m.at(c) != kCellFree) {
        // Only the padding the robot stands in (the cells next to it) may be crossed.
        if (!grid.near_robot(c, robot)) {
          EXPECT_TRUE(std::isinf(dist[i]));
        }
        continue;
      }
      if (steps[i] >= 0) {
        EXPECT_LE(dist[i], steps[i] * 0.05 + 1e-4);
      }
      if (std::isfinite(dist[i])) {
        const int chess = std::max(std::abs(c.col - robot.col), std::abs(c.row - robot.row));
        EXPECT_GE(dist[i], chess * 0.05 - 1e-4);
      }
    }
  }
}

// A known free 6 x 4 m room with a 1 m door in its east wall onto an unknown 6 x 4 m room; a
// 0.3 x 0.3 m unknown pocket beside the robot; a partition hides the door from the robot.
struct TwoRooms {
  OccupancyMap map = filled(260, 80, kCellUnknown);
  Cell robot{30, 40};
  TwoRooms() {
    fill_box(map, 0, 0, 120, 80, kCellFree);
    fill_box(map, 0, 0, 120, 2, kCellOccupied);
    fill_box(map, 0, 78, 120, 80, kCellOccupied);
    fill_box(map, 0, 0, 2, 80, kCellOccupied);
    fill_box(map, 120, 0, 122, 80, kCellOccupied);
    fill_box(map, 120, 30, 122, 50, kCellFree);    // the door
    fill_box(map, 40, 60, 46, 66, kCellUnknown);   // the pocket (0.09 m²)
    fill_box(map, 60, 10, 62, 70, kCellOccupied);  // the partition
  }
  // The planners' view of the map as it is now (no padding allowance).
  PlanningGrid grid() const {
    PlannerConfig pc;
    pc.robot_radius = 0.0;
    PlanningGrid g(pc);
    g.set_map(map);
    return g;
  }
};

TEST(ChooseViewpoint, LooksThroughTheDoorNotIntoTheSmallPocket) {
  TwoRooms rooms;
  const PlanningGrid grid = rooms.grid();
  ViewpointConfig config;
  const auto choice = choose_viewpoint(grid, rooms.robot, config);
  ASSERT_TRUE(choice.best);
  EXPECT_GT(choice.candidates, 10);
  EXPECT_GE(choice.best->cell.col, 90) << "near the door";
  EXPECT_GT(choice.best->gain, 5.0);
  EXPECT_NEAR(choice.best->score,
              choice.best->gain * std::exp(-config.distance_decay * choice.best->path), 1e-9);
}

TEST(ChooseViewpoint, ShadowsNoViewpointSeesEnoughOfAreClosed) {
  TwoRooms rooms;
  fill_box(rooms.map, 120, 30, 122, 50, kCellOccupied);  // the door shut: only the pocket left
  const PlanningGrid grid = rooms.grid();
  ViewpointConfig config;
  EXPECT_FALSE(choose_viewpoint(grid, rooms.robot, config).best);
  config.min_gain = 0.05;  // 0.09 m² is now worth a look
  const auto pocket = choose_viewpoint(grid, rooms.robot, config);
  ASSERT_TRUE(pocket.best);
  EXPECT_LE(std::max(std::abs(pocket.best->cell.col - 43), std::abs(pocket.best->cell.row - 63)),
            80 + 3)
      << "within reach (4 m) of the pocket";
}

TEST(ChooseViewpoint, GoalsGivenUpAreNotChosenAgainAndTheCurrentGoalIsScored) {
  TwoRooms rooms;
  const PlanningGrid grid = rooms.grid();
  ViewpointConfig config;
  const auto first = choose_viewpoint(grid, rooms.robot, config);
  ASSERT_TRUE(first.best);
  const auto second =
      choose_viewpoint(grid, rooms.robot, config, {first.best->cell}, 10, first.best->cell);
  ASSERT_TRUE(second.best);
  EXPECT_GT(std::max(std::abs(second.best->cell.col - first.best->cell.col),
                     std::abs(second.best->cell.row - first.best->cell.row)),
            10);
  ASSERT_TRUE(second.current);
  EXPECT_DOUBLE_EQ(second.current->score, first.best->score);
}

// Oracle: the pruned search finds the viewpoint the exhaustive one does, on random maps of
// known rooms with unknown patches of every size.
TEST(ChooseViewpoint, ThePrunedSearchChoosesWhatCastingEveryCandidateChooses) {
  std::mt19937 rng(11);
  int pruned_found = 0;
  for (int trial = 0; trial < 12; ++trial) {
    OccupancyMap m = filled(240, 160, kCellFree);
    std::uniform_int_distribution<int> col(0, 239), row(0, 159), size(2, 40), kind(0, 2);
    for (int i = 0; i < 25; ++i) {
      const int c = col(rng), r = row(rng), w = size(rng), h = size(rng);
      fill_box(m, c, r, std::min(240, c + w), std::min(160, r + h),
               kind(rng) == 0 ? kCellOccupied : kCellUnknown);
    }
    const Cell robot{col(rng), row(rng)};
    fill_box(m, std::max(0, robot.col - 3), std::max(0, robot.row - 3),
             std::min(240, robot.col + 4), std::min(160, robot.row + 4), kCellFree);
    PlannerConfig pc;
    pc.robot_radius = 0.0;
    PlanningGrid grid(pc);
    grid.set_map(m);
    ViewpointConfig config;
    const auto pruned = choose_viewpoint(grid, robot, config);
    const auto all =
        choose_viewpoint(grid, robot, config, {}, 10, std::nullopt, ViewpointSearch::kExhaustive);
    ASSERT_EQ(pruned.best.has_value(), all.best.has_value()) << "trial " << trial;
    if (!all.best) continue;
    ++pruned_found;
    EXPECT_DOUBLE_EQ(pruned.best->score, all.best->score) << "trial " << trial;
  }
  EXPECT_GT(pruned_found, 6);
}

}  // namespace
}  // namespace slamnav::planner
