#include <gtest/gtest.h>

#include <cmath>

#include "sim/world.hpp"

#include <cstdlib>

using namespace slamnav::sim;

TEST(World, RayCastingMatchesTheRectanglesGeometry) {
  World w;
  w.box(0, 0, 6, 4);
  const Eigen::Vector2d p(1.0, 1.5);
  for (double a = -M_PI; a < M_PI; a += 0.013) {
    const double dx = std::cos(a), dy = std::sin(a);
    double expected = 1e9;
    if (std::abs(dx) > 1e-12) expected = std::min(expected, ((dx > 0 ? 6.0 : 0.0) - p.x()) / dx);
    if (std::abs(dy) > 1e-12) expected = std::min(expected, ((dy > 0 ? 4.0 : 0.0) - p.y()) / dy);
    const auto hit = w.cast(p, a, 25.0);
    ASSERT_TRUE(hit) << a;
    EXPECT_NEAR(*hit, expected, 1e-9) << a;
  }
  EXPECT_FALSE(w.cast(p, 0.0, 4.0)) << "the wall is 5 m away, beyond max range";
}

TEST(World, ThinPoleAndClearance) {
  World w = small_room_world();
  const Eigen::Vector2d chair = w.circles.at(0).centre;
  const Eigen::Vector2d from(1.0, 1.0);
  const double a = std::atan2(chair.y() - from.y(), chair.x() - from.x());
  const auto hit = w.cast(from, a, 25.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, (chair - from).norm() - 0.025, 1e-9);
  EXPECT_NEAR(w.clearance({3.0, 0.5}), 0.5, 1e-9) << "half a metre from the south wall";
}

TEST(World, GlassIsSeenOnlyNearNormalIncidence) {
  World w;
  w.box(0, 0, 10, 10);
  w.segments.push_back({{5, 0}, {5, 10}, true});
  EXPECT_NEAR(*w.cast({2, 5}, 0.0, 25.0), 3.0, 1e-9);
  EXPECT_NEAR(*w.cast({2, 5}, 0.6, 25.0), (10.0 - 5.0) / std::sin(0.6), 1e-9)
      << "through the glass";
}

TEST(World, BuiltInWorldsAreClosedAndTheirSpansTrue) {
  for (const std::string name : {"office", "small_room", "corridor", "semi_closed", "loop"}) {
    const World w = builtin_world(name);
    // Closed: rays from the start in every direction hit something within 50 m.
    for (double a = -M_PI; a < M_PI; a += 0.01)
      ASSERT_TRUE(w.cast(w.start.translation(), a, 50.0)) << name << " " << a;
    EXPECT_GT(w.clearance(w.start.translation()), 0.3)
        << name << ": the start has room for the robot";
    for (const auto& s : w.spans) {
      const auto fwd = w.cast(s.point, s.direction, 100.0);
      const auto back = w.cast(s.point, s.direction + M_PI, 100.0);
      ASSERT_TRUE(fwd && back) << name << " " << s.name;
      EXPECT_NEAR(*fwd + *back, s.length, 1e-9) << name << " " << s.name;
    }
  }
  EXPECT_THROW(builtin_world("castle"), std::invalid_argument);
}

TEST(World, TheLoopWorldHasADrivableRingOfOver60Metres) {
  const World w = loop_world();
  // The ring's centre line: a rectangle 1.5 m in from the outer wall.
  const std::vector<Eigen::Vector2d> corners = {{1.5, 1.5}, {24.5, 1.5}, {24.5, 16.5}, {1.5, 16.5}};
  double length = 0.0;
  for (size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector2d a = corners[i];
    const Eigen::Vector2d b = corners[(i + 1) % corners.size()];
    length += (b - a).norm();
    for (double f = 0.0; f <= 1.0; f += 0.01)
      ASSERT_GT(w.clearance(a + f * (b - a)), 0.3)
          << "room for the robot at " << (a + f * (b - a)).transpose();
  }
  EXPECT_GE(length, 60.0);
  // No shortcut through the inner block: from the west corridor, east is the inner wall.
  EXPECT_NEAR(*w.cast({1.5, 9.0}, 0.0, 50.0), 1.5, 1e-9);
}

TEST(World, OfficeDoorsLetTheRobotThrough) {
  const World w = office_world();
  // The 0.9 m door at x = 4 on the north corridor wall: its centre has 0.45 m clearance.
  EXPECT_NEAR(w.clearance({4.0, 16.5}), 0.45, 1e-9);
  EXPECT_GE(w.clearance({4.0, 16.5}), 0.30);
}

TEST(World, ALidarOnAWallsLineInADoorwaySeesTheJambNotAlongTheWall) {
  const World w = office_world();
  // 1 cm off the north wall's line in the door at x = 4 (jambs at 3.55 and 4.45): east and west
  // the beams end on the frames' faces, as they would on a real jamb, not metres along the wall.
  for (const double dy : {-0.01, 0.0, 0.01}) {
    EXPECT_NEAR(w.cast({4.0, 16.5 + dy}, 0.0, 25.0).value_or(99.0), 0.45, 1e-9) << dy;
    EXPECT_NEAR(w.cast({4.0, 16.5 + dy}, M_PI, 25.0).value_or(99.0), 0.45, 1e-9) << dy;
  }
  // The frames sit inside the wall's ends: the door stays 0.9 m wide.
  EXPECT_NEAR(w.clearance({4.0, 16.5}), 0.45, 1e-9);
}

TEST(World, AMapServerMapIsAWorldToo) {
  // A 6 x 4 m room drawn on a 5 cm grid, saved and loaded back as a world.
  slamnav::OccupancyMap map(slamnav::GridGeometry(0.05, {-0.5, -0.5}, 140, 100),
                            slamnav::kCellFree);
  for (size_t i = 0; i < map.cells().size(); ++i) {
    const Eigen::Vector2d p = map.geometry().cell_center(map.geometry().cell_of_index(i));
    if (p.x() < 0.0 || p.x() > 6.0 || p.y() < 0.0 || p.y() > 4.0) map[i] = slamnav::kCellOccupied;
  }
  char pattern[] = "/tmp/slamnav-mapworld-XXXXXX";
  const std::string stem = std::string(mkdtemp(pattern)) + "/room";
  slamnav::save_map(map, stem);
  const World w = load_world(stem + ".yaml");
  ASSERT_TRUE(w.grid);
  EXPECT_GT(w.clearance(w.start.translation()), 0.35);
  const auto east = w.cast({1.0, 2.0}, 0.0, 25.0);
  ASSERT_TRUE(east);
  EXPECT_NEAR(*east, 5.0, 0.06) << "within a cell of the drawn wall";
  EXPECT_NEAR(w.clearance({1.0, 2.0}), 1.0, 0.06);
  EXPECT_THROW(load_world("/nonexistent/map.yaml"), std::runtime_error);
}
