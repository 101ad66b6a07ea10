// Obstacles from depth: frames rendered by the simulator's depth camera (an independent ray
// caster) back-projected by the layer land on the surfaces they came from; the furniture
// room's low box, which the LIDAR does not see, blocks the pathing map around it and is
// cleared once the floor is seen where it was; frames wait for a scan's pose and are placed by
// the odometry between.
#include <gtest/gtest.h>

#include <cmath>

#include "mapper/depth_layer.hpp"
#include "sim/depth_camera.hpp"
#include "sim/world.hpp"

namespace {

using slamnav::Pose2;
using slamnav::mapper::DepthLayer;
using slamnav::mapper::DepthLayerConfig;
using slamnav::mapper::DepthObstacles;
using slamnav::sim::DepthCamera;
using slamnav::sim::DepthCameraConfig;
using slamnav::sim::World;

slamnav::DepthImage render(const World& world, const Pose2& pose,
                           const DepthCameraConfig& camera = {}) {
  return DepthCamera(camera, 1).render(world, pose, nullptr);
}

slamnav::DepthImage at(slamnav::DepthImage frame, int64_t utime) {
  frame.utime = utime;
  return frame;
}

DepthLayerConfig enabled() {
  DepthLayerConfig c;
  c.enabled = true;
  return c;
}

bool blocks_near(const DepthLayer& layer, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  for (const auto& p : layer.obstacles())
    if ((p.array() >= lo.array() - 0.05).all() && (p.array() <= hi.array() + 0.05).all())
      return true;
  return false;
}

TEST(DepthLayer, EveryPixelBackProjectsOntoTheWallOrTheFloorItWasRenderedFrom) {
  World wall;
  wall.wall(2.15, -20.0, 2.15, 20.0);
  const slamnav::DepthImage r = render(wall, Pose2());
  int on_wall = 0, on_floor = 0;
  for (int v = 0; v < r.height; ++v) {
    for (int u = 0; u < r.width; ++u) {
      const int16_t mm = r.depth_mm[static_cast<size_t>(v) * r.width + u];
      if (mm == 0) continue;
      const Eigen::Vector3d p = slamnav::depth_point(r, u, v, mm / 1000.0);
      const bool wall_hit = std::abs(p.x() - 2.15) < 0.01;
      const bool floor_hit = std::abs(p.z()) < 0.01;
      ASSERT_TRUE(wall_hit || floor_hit) << u << "," << v << ": " << p.transpose();
      on_wall += wall_hit;
      on_floor += floor_hit;
    }
  }
  EXPECT_GT(on_wall, 1000);
  EXPECT_GT(on_floor, 1000);
}

TEST(DepthLayer, TheLowBoxTheLidarMissesBlocksThePathingMapAroundItAfterTwoFrames) {
  const World room = slamnav::sim::furniture_room_world();
  const Pose2 robot(1.6, 1.4, 0.0);  // facing the box at x 2.6-3.0, y 1.2-1.6
  const slamnav::DepthImage r = render(room, robot);
  DepthLayer layer(enabled(), 0.05);
  layer.add(r, robot);
  EXPECT_FALSE(blocks_near(layer, {2.6, 1.2}, {3.0, 1.6})) << "one frame is not enough";
  EXPECT_EQ(layer.blocking_cells(), 0u);
  layer.add(r, robot);
  EXPECT_TRUE(blocks_near(layer, {2.6, 1.2}, {3.0, 1.6}));
  EXPECT_EQ(layer.blocking_cells(), layer.obstacles().size());
  for (const auto& p : layer.obstacles()) {
    // Nothing between the robot and the box, nor on the floor beside it.
    EXPECT_FALSE(p.x() < 2.5 && p.x() > 1.6) << p.transpose();
  }
  slamnav::OccupancyMap pathing(slamnav::GridGeometry(0.05, {0.0, 0.0}, 120, 100),
                                slamnav::kCellFree);
  layer.block(pathing, 0.30);
  const auto& g = pathing.geometry();
  EXPECT_EQ(pathing.at(g.world_to_cell({2.42, 1.41})), slamnav::kCellOccupied)
      << "within the robot's radius of the box";
  EXPECT_EQ(pathing.at(g.world_to_cell({2.0, 1.41})), slamnav::kCellFree);
}

TEST(DepthLayer, ABoxTakenAwayIsClearedByTheRaysThatNowPassWhereItWas) {
  World room = slamnav::sim::furniture_room_world();
  const Pose2 robot(1.6, 1.4, 0.0);
  DepthLayer layer(enabled(), 0.05);
  const slamnav::DepthImage with_box = render(room, robot);
  for (int i = 0; i < 3; ++i) layer.add(with_box, robot);
  ASSERT_TRUE(blocks_near(layer, {2.6, 1.2}, {3.0, 1.6}));
  room.solids.erase(std::remove_if(room.solids.begin(), room.solids.end(),
                                   [](const slamnav::sim::Solid& s) {
                                     return s.min.x() == 2.6 && s.max.z() < 0.2;
                                   }),
                    room.solids.end());
  const slamnav::DepthImage without = render(room, robot);
  for (int i = 0; i < 4; ++i) layer.add(without, robot);
  EXPECT_FALSE(blocks_near(layer, {2.6, 1.2}, {3.0, 1.6}));
}

TEST(DepthLayer, ATableTopStaysWhileTheFloorUnderItIsSeen) {
  const World room = slamnav::sim::furniture_room_world();
  const Pose2 robot(0.6, 3.4, 0.0);  // facing a table (x 1.5-2.7, y 3.0-3.8, top 0.38-0.42 m)
  const slamnav::DepthImage r = render(room, robot);
  DepthLayer layer(enabled(), 0.05);
  for (int i = 0; i < 10; ++i) layer.add(r, robot);
  EXPECT_TRUE(blocks_near(layer, {1.5, 3.1}, {1.6, 3.7})) << "the top's front edge";
  bool under_the_top_seen = false;
  for (int v = 0; v < r.height; ++v) {
    const int16_t mm = r.depth_mm[static_cast<size_t>(v) * r.width + 80];
    const auto p = slamnav::depth_point(r, 80, v, mm / 1000.0);
    under_the_top_seen |= mm > 0 && std::abs(p.z()) < 0.01 && p.x() + robot.x > 1.6;
  }
  EXPECT_TRUE(under_the_top_seen) << "the camera sees the floor under the table";
}

TEST(DepthLayer, AFrameWhoseSizesIntrinsicsOrMountCannotBeUsedIsToldWhy) {
  const slamnav::DepthImage r = render(slamnav::sim::furniture_room_world(), Pose2());
  EXPECT_EQ(slamnav::depth_frame_problem(r), "");
  auto problem = [&](auto change) {
    slamnav::DepthImage f = r;
    change(f);
    return slamnav::depth_frame_problem(f);
  };
  using F = slamnav::DepthImage;
  EXPECT_NE(problem([](F& f) { f.depth_mm.pop_back(); }).find("19199 depths for 160 x 120"),
            std::string::npos);
  EXPECT_NE(problem([](F& f) { f.width = 1 << 20; }).find("pixels (1 to 4096"), std::string::npos);
  EXPECT_NE(problem([](F& f) { f.fx = NAN; }).find("not a finite"), std::string::npos);
  EXPECT_NE(problem([](F& f) { f.fy = 1e-300; }).find("focal lengths"), std::string::npos);
  EXPECT_NE(problem([](F& f) { f.cx = -5.0; }).find("principal point"), std::string::npos);
  EXPECT_NE(problem([](F& f) { f.mount_z = 1e9; }).find("more than 10 m"), std::string::npos);
}

TEST(DepthObstacles, AFrameWaitsForAScanPoseAndIsPlacedByTheOdometryBetween) {
  const World room = slamnav::sim::furniture_room_world();
  // The frame was taken at 1.0 s from (1.6, 1.4); the robot then drove 0.1 m on, to where the
  // scan at 1.1 s placed it. The odometry frame is 1 m off the map's, which must not matter.
  const slamnav::DepthImage r = render(room, Pose2(1.6, 1.4, 0.0));
  DepthObstacles depth(enabled(), 0.05);
  depth.on_odometry(900'000, Pose2(0.6, 0.4, 0.0));
  depth.on_odometry(1'000'000, Pose2(0.6, 0.4, 0.0));
  depth.on_odometry(1'100'000, Pose2(0.7, 0.4, 0.0));
  for (int i = 0; i < 2; ++i) depth.on_frame(at(r, 1'000'000));
  depth.on_pose(950'000, Pose2(1.65, 1.4, 0.0));
  EXPECT_EQ(depth.frames_used(), 0) << "a scan before the frames places none";
  depth.on_pose(1'100'000, Pose2(1.7, 1.4, 0.0));
  EXPECT_EQ(depth.frames_used(), 2);
  EXPECT_TRUE(blocks_near(depth.layer(), {2.6, 1.2}, {3.0, 1.6}));
  for (const auto& p : depth.layer().obstacles()) EXPECT_GT(p.x(), 2.55) << p.transpose();
}

TEST(DepthObstacles, WithoutOdometryOnlyAFrameNearTheScanIsPlacedAndTheRestCounted) {
  const slamnav::DepthImage r = render(slamnav::sim::furniture_room_world(), Pose2(1.6, 1.4, 0.0));
  DepthObstacles depth(enabled(), 0.05);
  depth.on_frame(at(r, 1'000'000));  // 0.5 s before the scan
  depth.on_frame(at(r, 1'400'000));  // 0.1 s before it
  depth.on_pose(1'500'000, Pose2(1.6, 1.4, 0.0));
  EXPECT_EQ(depth.frames_used(), 1);
  EXPECT_EQ(depth.frames_dropped(), 1);
  for (size_t i = 0; i < DepthObstacles::kMaxWaiting + 5; ++i) depth.on_frame(at(r, 2'000'000));
  EXPECT_EQ(depth.frames_dropped(), 6) << "the oldest waiting frames make room";
}

}  // namespace
