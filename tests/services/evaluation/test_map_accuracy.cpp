#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "evaluation/map_accuracy.hpp"

using namespace slamnav;

namespace {
// A 4 x 3 m room on a 5 cm grid whose cell centres fall on the walls (origin -1.025), as a
// scanner maps thin walls: the cells the surface passes through are occupied.
OccupancyMap room() {
  OccupancyMap map(GridGeometry(0.05, {-1.025, -1.025}, 140, 120), kCellFree);
  for (int c = 0; c < 140; ++c) {
    for (int r = 0; r < 120; ++r) {
      const Eigen::Vector2d p = map.geometry().cell_center({c, r});
      const bool inside = p.x() > 0.01 && p.x() < 3.99 && p.y() > 0.01 && p.y() < 2.99;
      const bool within = p.x() > -0.01 && p.x() < 4.01 && p.y() > -0.01 && p.y() < 3.01;
      map.at({c, r}) = inside ? kCellFree : (within ? kCellOccupied : kCellUnknown);
    }
  }
  return map;
}
}  // namespace

TEST(MapAccuracy, MeasuresWallToWallWithinACell) {
  const auto map = room();
  const auto width = eval::measure_span(map, {1.3, 1.7}, 0.0);
  const auto height = eval::measure_span(map, {2.2, 0.4}, M_PI / 2);
  ASSERT_TRUE(width && height);
  EXPECT_NEAR(*width, 4.0, 0.01);
  EXPECT_NEAR(*height, 3.0, 0.01);
  const auto diagonal = eval::measure_span(map, {2.0, 1.5}, std::atan2(3.0, 4.0));
  ASSERT_TRUE(diagonal);
  EXPECT_NEAR(*diagonal, 5.0, 0.1);
}

TEST(MapAccuracy, NoWallMeansNoMeasurement) {
  OccupancyMap open(GridGeometry(0.05, {0, 0}, 40, 40), kCellFree);
  EXPECT_FALSE(eval::measure_span(open, {1.0, 1.0}, 0.0));
  const auto errors = eval::map_accuracy(
      room(), {{"width", {1.0, 1.0}, 0.0, 4.0}, {"outside", {-0.5, 1.0}, 0.0, 1.0}});
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NEAR(errors[0].error(), 0.0, 0.05);
  EXPECT_FALSE(errors[1].measured);
}

TEST(MapAccuracy, TheLargestErrorIsOverMeasuredSpansAndNothingMeasuredIsAnError) {
  const auto errors = eval::map_accuracy(
      room(), {{"width", {1.0, 1.0}, 0.0, 3.9}, {"outside", {-0.5, 1.0}, 0.0, 1.0}});
  EXPECT_NEAR(eval::largest_span_error(errors), 0.1, 0.05);
  const auto none = eval::map_accuracy(room(), {{"outside", {-0.5, 1.0}, 0.0, 1.0}});
  EXPECT_THROW(eval::largest_span_error(none), std::invalid_argument);
  EXPECT_THROW(eval::largest_span_error({}), std::invalid_argument);
}

TEST(MapAccuracy, FreeAreaCountsOnlyFreeCells) {
  // The room's free inside is the cells whose centres are strictly inside 4 x 3 m: 79 x 59.
  EXPECT_NEAR(eval::free_area_m2(room()), 79 * 59 * 0.0025, 1e-9);
  OccupancyMap unknown(GridGeometry(0.1, {0, 0}, 30, 20), kCellUnknown);
  EXPECT_EQ(eval::free_area_m2(unknown), 0.0);
  unknown.at({3, 4}) = kCellFree;
  unknown.at({5, 4}) = kCellOccupied;
  EXPECT_NEAR(eval::free_area_m2(unknown), 0.01, 1e-12);
}

TEST(MapAccuracy, CrispShareCountsWallsSeenFromOneSide) {
  auto map = room();
  EXPECT_DOUBLE_EQ(eval::crisp_share(map), 1.0) << "every wall cell has the room on one side only";
  const long walls = std::count(map.cells().begin(), map.cells().end(), kCellOccupied);
  // Speckles in the free space, and a wall drawn a second time 1.2 m inside the room.
  for (int i = 0; i < 10; ++i) map.at({30 + 5 * i, 40}) = kCellOccupied;
  for (int r = 30; r < 70; ++r) map.at({24, r}) = kCellOccupied;
  // Only the second line's two ends have free space on one side.
  EXPECT_NEAR(eval::crisp_share(map),
              static_cast<double>(walls + 2) / static_cast<double>(walls + 10 + 40), 1e-12);
  EXPECT_THROW(eval::crisp_share(OccupancyMap(GridGeometry(0.05, {0, 0}, 10, 10), kCellFree)),
               std::invalid_argument);
}

TEST(MapAccuracy, StrayObstaclesAreTheOccupiedCellsFarFromEverySurface) {
  const auto surfaces = room();
  // The map: the same room on another grid (10 cm cells) with its x walls drawn 5 cm east
  // (cell centres at x 0.05 and 4.05, y 0 and 3), so every wall is within the tolerance, and a
  // person's trail of 7 cells across the room's middle.
  OccupancyMap map(GridGeometry(0.1, {-1.0, -1.05}, 70, 60), kCellFree);
  for (int col = 10; col <= 50; ++col) map.at({col, 10}) = map.at({col, 40}) = kCellOccupied;
  for (int row = 10; row <= 40; ++row) map.at({10, row}) = map.at({50, row}) = kCellOccupied;
  EXPECT_DOUBLE_EQ(eval::stray_obstacle_area(map, surfaces, 0.08), 0.0);
  for (int col = 26; col <= 32; ++col) map.at({col, 25}) = kCellOccupied;
  EXPECT_NEAR(eval::stray_obstacle_area(map, surfaces, 0.08), 7 * 0.01, 1e-12);
  // A cell 0.1 m inside the south wall is stray only with a tolerance under that.
  map.at({30, 11}) = kCellOccupied;
  EXPECT_NEAR(eval::stray_obstacle_area(map, surfaces, 0.15), 7 * 0.01, 1e-12);
  EXPECT_NEAR(eval::stray_obstacle_area(map, surfaces, 0.08), 8 * 0.01, 1e-12);
  EXPECT_THROW(eval::stray_obstacle_area(map, surfaces, 0.0), std::invalid_argument);
  EXPECT_THROW(eval::stray_obstacle_area(
                   OccupancyMap(GridGeometry(0.05, {0, 0}, 10, 10), kCellFree), surfaces, 0.2),
               std::invalid_argument);
}

// A person standing in view at the end: their cells within the reach of where they were are
// made free and counted; a wall of the world within that reach, obstacles beyond it and the
// rest of the map are left as they were.
TEST(MapAccuracy, ThePersonsCellsAtTheEndAreLeftOutAndCounted) {
  OccupancyMap surfaces(GridGeometry(0.05, {0.0, 0.0}, 120, 80), kCellFree);
  for (int col = 0; col < 120; ++col) surfaces.at({col, 30}) = kCellOccupied;  // y 1.525
  OccupancyMap map(GridGeometry(0.1, {0.0, 0.0}, 60, 40), kCellFree);
  for (int col = 0; col < 60; ++col) map.at({col, 15}) = kCellOccupied;    // the wall, y 1.55
  for (int row = 18; row <= 22; ++row) map.at({30, row}) = kCellOccupied;  // 5 cells at x 3.05
  map.at({45, 20}) = kCellOccupied;  // a dot elsewhere, left behind earlier
  const auto [without, area] =
      eval::without_obstacles_near(map, {{3.0, 2.0}, {3.1, 2.05}}, 0.5, surfaces, 0.2);
  EXPECT_NEAR(area, 5 * 0.01, 1e-12);
  for (int row = 18; row <= 22; ++row) EXPECT_EQ(without.at({30, row}), kCellFree);
  EXPECT_EQ(without.at({45, 20}), kCellOccupied);
  for (int col = 0; col < 60; ++col) EXPECT_EQ(without.at({col, 15}), kCellOccupied);
  const auto [unchanged, none] = eval::without_obstacles_near(map, {}, 0.5, surfaces, 0.2);
  EXPECT_EQ(unchanged.cells(), map.cells());
  EXPECT_DOUBLE_EQ(none, 0.0);
}

TEST(OccupancyMapFiles, SaveThenLoadIsTheSameMap) {
  char pattern[] = "/tmp/slamnav-map-XXXXXX";
  const std::string stem = std::string(mkdtemp(pattern)) + "/office";
  const auto map = room();
  save_map(map, stem);
  const auto back = load_map(stem + ".yaml");
  ASSERT_EQ(back.geometry().width(), map.geometry().width());
  ASSERT_EQ(back.geometry().height(), map.geometry().height());
  EXPECT_DOUBLE_EQ(back.geometry().resolution(), 0.05);
  EXPECT_NEAR(back.geometry().origin().x(), -1.025, 1e-12);
  EXPECT_EQ(back.cells(), map.cells());
  EXPECT_THROW(load_map(stem + "-missing.yaml"), std::runtime_error);
}
