// Oracle: the blocks DrawingTally counts for scans are, within 5 %, the blocks a ScanMap's
// sparse store holds after drawing the same scans, and never fewer: for random scans (walls,
// far and near ends, negative coordinates) under the settings that change what is written.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "mapper/drawing_tally.hpp"
#include "mapper/submap_walls.hpp"

namespace slamnav::mapper {
namespace {

struct Scan {
  Pose2 pose;
  Eigen::Vector2d sensor;
  std::vector<Eigen::Vector2d> points;
};

// A 360-beam scan of a random room around a random pose: walls 1-15 m off, a few beams
// far out through a door.
Scan random_scan(std::mt19937& rng) {
  std::uniform_real_distribution<double> place(-30.0, 30.0), turn(-M_PI, M_PI), wall(1.0, 15.0),
      far(15.0, 60.0), chance(0.0, 1.0);
  Scan s{Pose2(place(rng), place(rng), turn(rng)), Eigen::Vector2d(0.12, -0.03), {}};
  const double near_wall = wall(rng), far_wall = wall(rng);
  for (int i = 0; i < 360; ++i) {
    const double a = i * M_PI / 180.0;
    const double r = chance(rng) < 0.05
                         ? far(rng)
                         : std::min(near_wall / std::max(std::abs(std::cos(a)), 0.05),
                                    far_wall / std::max(std::abs(std::sin(a)), 0.05));
    s.points.push_back(s.sensor + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return s;
}

void expect_tally_bounds_the_drawing(const MapConfig& how, uint32_t seed) {
  std::mt19937 rng(seed);
  ScanMap map(how);
  DrawingTally tally(how);
  for (int i = 0; i < 12; ++i) {
    const Scan s = random_scan(rng);
    draw_scan(map, s.pose, s.sensor, s.points);
    tally.add(s.pose, s.sensor, s.points);
    const size_t drawn = dynamic_cast<const SparseCellStore&>(map.cells()).block_count();
    ASSERT_GE(tally.blocks(), drawn) << "after scan " << i;
    EXPECT_LE(static_cast<double>(tally.blocks()), 1.05 * static_cast<double>(drawn) + 2.0)
        << "after scan " << i;
  }
  EXPECT_GE(tally.bytes(), static_cast<double>(map.cells().memory_bytes()));
}

TEST(DrawingTally, CountsTheBlocksADrawingWritesWithRayClearing) {
  expect_tally_bounds_the_drawing(MapConfig{}, 1);
}

TEST(DrawingTally, CountsTheBlocksADrawingWritesWithoutRayClearing) {
  MapConfig how;
  how.ray_clearing = false;
  expect_tally_bounds_the_drawing(how, 2);
}

TEST(DrawingTally, CountsTheBlocksOfKeptGrazedWallsAndAWideNearestReach) {
  MapConfig how;
  how.keep_grazed_walls = true;
  how.nearest_radius = 1.3;
  how.traversed_radius = 0.0;
  expect_tally_bounds_the_drawing(how, 3);
}

TEST(DrawingTally, CountsTheBlocksOfCellsThatDoNotDivideAMetre) {
  MapConfig how;
  how.resolution = 0.03;  // 33 cells a block: 0.99 m
  expect_tally_bounds_the_drawing(how, 4);
  how.resolution = 0.1;
  expect_tally_bounds_the_drawing(how, 5);
}

// A hostile file's blocks are not all held to refuse it: the count stops at its limit.
TEST(DrawingTally, StopsCountingAtItsLimit) {
  std::mt19937 rng(6);
  const Scan s = random_scan(rng);
  DrawingTally unlimited{MapConfig{}};
  unlimited.add(s.pose, s.sensor, s.points);
  ASSERT_GT(unlimited.blocks(), 20u);
  DrawingTally limited(MapConfig{}, 20);
  limited.add(s.pose, s.sensor, s.points);
  limited.add(s.pose, s.sensor, s.points);
  EXPECT_EQ(limited.blocks(), 20u);
  EXPECT_TRUE(limited.full());
  EXPECT_FALSE(unlimited.full());
}

}  // namespace
}  // namespace slamnav::mapper
