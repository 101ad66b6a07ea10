// The simulated depth camera: z-depth of a wall and of the floor from the camera's geometry,
// noise growing with the depth's square, and what the LIDAR's plane misses in the furniture
// room (table tops and low boxes) seen in depth and hit by the robot.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/depth_camera.hpp"
#include "sim/ideal_scan.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"

namespace {

using slamnav::Pose2;
using slamnav::sim::DepthCamera;
using slamnav::sim::DepthCameraConfig;
using slamnav::sim::World;

World wall_ahead(double x) {
  World w;
  w.wall(x, -20.0, x, 20.0);
  return w;
}

DepthCameraConfig level_camera() {
  DepthCameraConfig c;
  c.mount_pitch = 0.0;
  return c;
}

TEST(DepthCamera, AWallSquareToTheCameraHasOneZDepthAndTheFloorFollowsTheGeometry) {
  const DepthCameraConfig config = level_camera();
  const DepthCamera camera(config, 1);
  const auto frame = camera.render(wall_ahead(2.15), Pose2(0.0, 0.0, 0.0), nullptr);
  ASSERT_EQ(frame.width, 160);
  ASSERT_EQ(frame.height, 120);
  // The wall is 2 m ahead of the lens (mounted 0.15 m forward): every pixel on it reads 2 m,
  // corners too (z-depth, not the ray's length).
  EXPECT_EQ(frame.at(80, 60), 2000);
  EXPECT_EQ(frame.at(0, 0), 2000);
  EXPECT_EQ(frame.at(159, 40), 2000);
  // The rows below the horizon that meet the floor before the wall: z = mount_z / down.
  const int v = 110;
  const double down = (v + 0.5 - 60.0) / frame.fy;
  const double floor_depth = config.mount_z / down;
  ASSERT_LT(floor_depth, 2.0);
  EXPECT_NEAR(frame.at(80, v), 1000.0 * floor_depth, 1.0);
}

TEST(DepthCamera, NoReturnBeyondItsRangeAndTheNoiseGrowsWithTheDepthsSquare) {
  DepthCameraConfig config = level_camera();
  config.range_max = 4.0;
  EXPECT_EQ(DepthCamera(config, 1).render(wall_ahead(5.15), Pose2(), nullptr).at(80, 30), 0);
  config.noise = 0.004;
  for (const double depth : {1.0, 3.0}) {
    DepthCamera camera(config, 3);
    slamnav::DepthImage frame;
    ASSERT_TRUE(camera.sample(1'000'000, wall_ahead(depth + 0.15), Pose2(), nullptr, frame));
    double sum = 0.0, squares = 0.0;
    int n = 0;
    for (int v = 20; v < 55; ++v) {  // above the horizon, below the wall's top: all wall
      for (int u = 0; u < frame.width; ++u) {
        const double e = frame.at(u, v) / 1000.0 - depth;
        sum += e;
        squares += e * e;
        ++n;
      }
    }
    const double sigma = std::sqrt(squares / n - (sum / n) * (sum / n));
    EXPECT_NEAR(sigma, config.noise * depth * depth, 0.15 * config.noise * depth * depth)
        << depth << " m";
  }
}

TEST(DepthCamera, TheFurnitureRoomsLowBoxAndTableTopAreMissedByTheLidarAndSeenInDepth) {
  const World room = slamnav::sim::furniture_room_world();
  // Facing the low box (x 2.6-3.0, y 1.2-1.6) from 1 m before it.
  const Pose2 before_box(1.6, 1.4, 0.0);
  const auto box_range = room.cast(before_box.translation(), 0.0, 12.0);
  ASSERT_TRUE(box_range.has_value());
  EXPECT_NEAR(*box_range, 6.0 - 1.6, 1e-9) << "the scan plane passes over the box to the wall";
  DepthCameraConfig config;  // on its mast, looking 20 deg down
  const auto frame = DepthCamera(config, 1).render(room, before_box, nullptr);
  // The box's top (0.15 m) seen, 1.0-1.4 m ahead of the robot's centre.
  bool box_seen = false;
  for (int v = 0; v < frame.height && !box_seen; ++v) {
    const double z = frame.at(80, v) / 1000.0;
    const double down = (v + 0.5 - 60.0) / frame.fy;
    const double p = config.mount_pitch;
    const double height = config.mount_z - z * (std::sin(p) + down * std::cos(p));
    const double ahead = z * (std::cos(p) - down * std::sin(p)) + config.mount_x;
    box_seen = z > 0.0 && std::abs(height - 0.15) < 0.01 && ahead > 0.95 && ahead < 1.45;
  }
  EXPECT_TRUE(box_seen) << "a pixel on the box's top";
  // A table (x 1.5-2.7, y 3.0-3.8, top 0.42 m): along y = 3.4 the scan plane meets only the
  // legs at its ends, not the top between them.
  const Pose2 before_table(0.6, 3.4, 0.0);
  const auto table_range = room.cast(before_table.translation(), 0.0, 12.0);
  ASSERT_TRUE(table_range.has_value());
  EXPECT_GT(*table_range, 2.7 - 0.6) << "under the top, between the legs";
  config.mount_pitch = 0.0;
  const auto level = DepthCamera(config, 1).render(room, before_table, nullptr);
  // Level at 0.45 m: a row a little below the centre meets the top's front face (0.38-0.42 m
  // high, 0.75 m ahead of the lens).
  EXPECT_NEAR(level.at(80, 66) / 1000.0, 1.5 - 0.6 - 0.15, 0.002);
}

TEST(DepthCamera, TheRobotHitsTheLowBoxTheLidarDoesNotSee) {
  slamnav::sim::SimConfig config;
  config.world = "furniture_room";
  config.start = {1.8, 1.4, 0.0};
  slamnav::sim::Simulation simulation(slamnav::sim::furniture_room_world(), config);
  slamnav::sim::StepOutput out;
  simulation.set_command(0.2, 0.0);  // 1.2 m at the box, 0.5 m ahead of the footprint
  for (int i = 0; i < 600; ++i) simulation.step(10'000, out);
  EXPECT_EQ(simulation.collisions(), 1);
  EXPECT_LT(simulation.pose().x, 2.6 - 0.3 + 0.01) << "stopped at the box";
  for (const auto& scan : out.scans) {
    for (size_t i = 0; i < scan.ranges.size(); ++i)
      if (std::abs(scan.angles[i]) < 0.05) {
        ASSERT_GT(scan.ranges[i], 2.0) << "ahead: the far wall";
      }
  }
}

}  // namespace
