#include <gtest/gtest.h>

#include <algorithm>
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

namespace {
double surface_distance(const World& w, const Eigen::Vector2d& p) {
  double best = 1e9;
  for (const auto& s : w.segments) {
    const Eigen::Vector2d ab = s.b - s.a;
    const double t = std::clamp((p - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (s.a + t * ab - p).norm());
  }
  for (const auto& c : w.circles) best = std::min(best, (p - c.centre).norm() - c.radius);
  return best;
}
}  // namespace

TEST(World, TheSurfaceMapHoldsWhatTheLidarMeetsAndNothingBefore) {
  // Oracle: the exact ray cast. Where a beam ends lies an occupied cell (within a cell's
  // diagonal), and the beam's path crosses only free cells where it passes no surface within
  // a cell (it may clip a door jamb's corner).
  const World w = office_world();
  const auto map = w.surface_map(0.05);
  const auto& g = map.geometry();
  const auto occupied_near = [&](const Eigen::Vector2d& p) {
    const slamnav::Cell c = g.world_to_cell(p);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const slamnav::Cell n{c.col + dc, c.row + dr};
        if (g.contains(n) && map.at(n) == slamnav::kCellOccupied) return true;
      }
    }
    return false;
  };
  int beams = 0;
  for (const Eigen::Vector2d& from : {Eigen::Vector2d(2.0, 15.0), Eigen::Vector2d(11.0, 20.0),
                                      Eigen::Vector2d(19.5, 8.0), Eigen::Vector2d(27.0, 25.0)}) {
    for (double a = -M_PI; a < M_PI; a += 0.01) {
      const auto hit = w.cast(from, a, 40.0);
      ASSERT_TRUE(hit) << "the office is closed";
      const Eigen::Vector2d d(std::cos(a), std::sin(a));
      EXPECT_TRUE(occupied_near(from + *hit * d)) << from.transpose() << " " << a;
      for (double t = 0.0; t < *hit; t += 0.02) {
        const Eigen::Vector2d p = from + t * d;
        if (surface_distance(w, p) < 0.05 * std::sqrt(2.0)) continue;
        ASSERT_EQ(map.at(g.world_to_cell(p)), slamnav::kCellFree)
            << from.transpose() << " " << a << " at " << t;
      }
      ++beams;
    }
  }
  EXPECT_EQ(beams, 4 * 629);
}
