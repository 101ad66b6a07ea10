// The wall follower: the line fit against known lines, and closed loop in the simulator: the
// room experiment of the Hector robot (a 12 x 8.4 m room and a 2.4 x 2.4 m model room, a
// simulated YDLIDAR X4, Hector SLAM with no odometry giving the pose): one lap closed, back
// at the start, no collision, the map's walls the room's length.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/wall_follower.hpp"
#include "mapper/hector.hpp"
#include "sim/simulation.hpp"

using slamnav::LaserScan;
using slamnav::Pose2;
using slamnav::controller::ControllerConfig;
using slamnav::controller::fit_wall;
using slamnav::controller::WallFollower;
using slamnav::controller::WallSide;
using slamnav::controller::WallState;

namespace {

std::vector<Eigen::Vector2d> line_points(double y0, double slope, double x0, double x1) {
  std::vector<Eigen::Vector2d> points;
  for (double x = x0; x <= x1; x += 0.02) points.emplace_back(x, y0 + slope * x);
  return points;
}

// A room whose bottom wall has a door `door` wide at its middle (none for 0), open beyond.
slamnav::sim::World room(double width, double height, double door = 0.0) {
  slamnav::sim::World w;
  w.name = "room";
  w.wall(0, 0, (width - door) / 2, 0);
  w.wall((width + door) / 2, 0, width, 0);
  w.wall(width, 0, width, height);
  w.wall(width, height, 0, height);
  w.wall(0, height, 0, 0);
  return w;
}

struct Lap {
  bool done = false;
  double seconds = 0.0;
  int collisions = 0;
  double pose_error_m = 0.0;                     // Hector's pose against the truth at the stop
  double from_start_m = 0.0;                     // the true stop from where the lap began
  double map_width_m = 0.0, map_height_m = 0.0;  // the room's size in Hector's map
  bool left_the_room = false;
  double nearest_to_door_m = 1e9;  // the robot's centre from the door's line, passing it
};

// The X4 robot on `base` in the room from `start`, the wall on the right at `distance`,
// Hector's pose.
Lap run_lap(double width, double height, const Pose2& start, double distance, double max_s,
            double resolution, double door = 0.0, const std::string& base = "differential") {
  slamnav::sim::SimConfig sim;
  sim.robot.base = base;
  sim.start = {start.x, start.y, start.theta};
  sim.lidar.model = "ydlidar_x4";
  sim.lidar.rotation_hz = 7.0;
  sim.lidar.samples_per_turn = 714;
  sim.lidar.range_min = 0.12;
  sim.lidar.range_max = 10.0;
  sim.lidar.range_noise = 0.005;
  sim.lidar.range_noise_fraction = 0.005;
  sim.lidar.dropout = 0.02;
  slamnav::sim::Simulation simulation(room(width, height, door), sim);
  slamnav::mapper::MapperConfig mapper_config;
  mapper_config.range_min = 0.12;
  mapper_config.range_max = 10.0;
  mapper_config.map.resolution = resolution;
  mapper_config.hector.resolution = resolution;
  mapper_config.hector.range_sigma = sim.lidar.range_noise;  // the X4's, as its config says
  mapper_config.hector.range_sigma_fraction = sim.lidar.range_noise_fraction;
  slamnav::mapper::HectorMapper hector(mapper_config);
  ControllerConfig limits;
  limits.base = base;
  limits.wall_follow.distance = distance;
  WallFollower follower(limits);
  Lap lap;
  std::optional<Pose2> truth_at_lap_start;
  Pose2 estimate, truth_at_estimate;
  std::vector<slamnav::sim::TruthSample> history;
  slamnav::sim::StepOutput out;
  while (!follower.done() && simulation.utime() < slamnav::to_microseconds(max_s)) {
    out = {};
    simulation.step(20'000, out);
    const auto& p = simulation.pose();
    if (p.x < 0 || p.y < 0 || p.x > width || p.y > height) lap.left_the_room = true;
    if (door > 0.0 && std::abs(p.x - width / 2) < door / 2)
      lap.nearest_to_door_m = std::min(lap.nearest_to_door_m, p.y);
    history.insert(history.end(), out.truth.begin(), out.truth.end());
    for (const auto& scan : out.scans) {
      estimate = hector.on_scan(scan).pose;
      // A scan's pose is the robot's at its first sample: 3 cm behind at 0.2 m/s and 7 Hz.
      for (auto t = history.rbegin(); t != history.rend(); ++t) {
        if (t->utime > scan.utime) continue;
        truth_at_estimate = t->pose;
        break;
      }
      const auto command = follower.step(scan.utime, slamnav::robot_frame_points(scan), estimate);
      simulation.set_command(command.v, command.omega, command.vy);
      if (!truth_at_lap_start && follower.lap_start()) truth_at_lap_start = simulation.pose();
    }
  }
  lap.done = follower.done();
  lap.seconds = slamnav::to_seconds(simulation.utime());
  lap.collisions = simulation.collisions();
  // Hector's map frame is the first scan's pose: the start.
  const Pose2 truth = start.inverse() * truth_at_estimate;
  lap.pose_error_m = (estimate.translation() - truth.translation()).norm();
  if (truth_at_lap_start)
    lap.from_start_m = (simulation.pose().translation() - truth_at_lap_start->translation()).norm();
  // The room's size in the map: between the mean positions (world frame) of the occupied
  // cells along opposite walls; a wall's cells lie either side of its face.
  const auto map = hector.render().visual_map();
  const auto& g = map.geometry();
  double sums[4] = {0, 0, 0, 0};  // left, right, bottom, top
  int counts[4] = {0, 0, 0, 0};
  const double band = 0.3;
  for (size_t i = 0; i < g.cell_count(); ++i) {
    if (map.cells()[i] != slamnav::kCellOccupied) continue;
    const Eigen::Vector2d c = start.transform(g.cell_center(g.cell_of_index(i)));
    const double across[4] = {c.x(), c.x(), c.y(), c.y()};
    const double along[4] = {c.y(), c.y(), c.x(), c.x()};
    const double wall[4] = {0.0, width, 0.0, height};
    const double length[4] = {height, height, width, width};
    for (int k = 0; k < 4; ++k) {
      // Away from the corners, where the other walls' cells lie within the band too.
      if (std::abs(across[k] - wall[k]) > band || along[k] < band || along[k] > length[k] - band)
        continue;
      sums[k] += across[k];
      ++counts[k];
    }
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(counts[k], 10) << "wall " << k;
  lap.map_width_m = sums[1] / counts[1] - sums[0] / counts[0];
  lap.map_height_m = sums[3] / counts[3] - sums[2] / counts[2];
  return lap;
}

// Hector's own finest cell; 1 % of the model room's 2.4 m is half a 5 cm cell.
constexpr double kResolution = 0.025;

// One lap closed with no collision, the stop near where the lap began, Hector's pose there
// within `max_pose_error` of the truth and the room's size in its map within 1 %.
void expect_a_closed_lap(const Lap& lap, double width, double height, double max_pose_error) {
  EXPECT_TRUE(lap.done) << "after " << lap.seconds << " s";
  EXPECT_EQ(lap.collisions, 0);
  EXPECT_LT(lap.from_start_m, 0.35);
  EXPECT_LT(lap.pose_error_m, max_pose_error);
  EXPECT_NEAR(lap.map_width_m, width, 0.01 * width);
  EXPECT_NEAR(lap.map_height_m, height, 0.01 * height);
}

}  // namespace

TEST(WallFit, AStraightWallsDistanceAndAngle) {
  // A wall on the right, 0.6 m away at the robot, turning left by atan(0.1) ahead.
  const auto fit =
      fit_wall(line_points(-0.6, 0.1, -0.3, 0.3), WallSide::kRight, 0.52, 2.0, 8, 0.05);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->distance, 0.6 * std::cos(std::atan(0.1)), 1e-6);
  EXPECT_NEAR(fit->angle, std::atan(0.1), 1e-6);
  EXPECT_LT(fit->rms, 1e-9);
  EXPECT_FALSE(fit_wall(line_points(-0.6, 0.0, -0.3, 0.3), WallSide::kLeft, 0.52, 2.0, 8, 0.05))
      << "no points on the left";
  // A corner in the sector is no line.
  auto corner = line_points(-0.6, 0.0, -0.3, 0.0);
  for (double y = -0.6; y <= 0.0; y += 0.02) corner.emplace_back(0.0, y);
  EXPECT_FALSE(fit_wall(corner, WallSide::kRight, 1.5, 2.0, 8, 0.05));
}

// The target at the stop is 2 cm; Hector's pose along the 12 m walls wanders by 1-5 cm
// (docs/controller.md, "Wall following"), so the big room is held to 5 cm.
TEST(WallFollower, ClosesALapOfTheTwelveByEightRoomWithHectorAndNoOdometry) {
  expect_a_closed_lap(run_lap(12.0, 8.4, Pose2(3.0, 2.0, 0.3), 0.6, 600.0, kResolution), 12.0, 8.4,
                      0.05);
}

TEST(WallFollower, ClosesALapOfTheModelRoom) {
  expect_a_closed_lap(run_lap(2.4, 2.4, Pose2(1.2, 1.0, 0.0), 0.5, 300.0, kResolution), 2.4, 2.4,
                      0.02);
}

TEST(WallFollower, DrivesAcrossADoorInTheWallItFollows) {
  const Lap lap = run_lap(12.0, 8.4, Pose2(3.0, 2.0, 0.3), 0.6, 600.0, kResolution, 1.1);
  EXPECT_TRUE(lap.done) << "after " << lap.seconds << " s";
  EXPECT_FALSE(lap.left_the_room);
  // Across the door as along the wall: not drawn into it (rounding the door's jamb as an
  // outside corner comes 10 cm closer).
  EXPECT_GT(lap.nearest_to_door_m, 0.6 - 0.05);
  EXPECT_EQ(lap.collisions, 0);
  EXPECT_LT(lap.from_start_m, 0.35);
}

// The Hector robot's own base: three omni wheels, the distance kept by driving sideways.
TEST(WallFollower, TheOmniRobotClosesALapOfTheTwelveByEightRoom) {
  expect_a_closed_lap(
      run_lap(12.0, 8.4, Pose2(3.0, 2.0, 0.3), 0.6, 600.0, kResolution, 0.0, "omni"), 12.0, 8.4,
      0.05);
}

TEST(WallFollower, TheOmniRobotClosesALapOfTheModelRoom) {
  expect_a_closed_lap(run_lap(2.4, 2.4, Pose2(1.2, 1.0, 0.0), 0.5, 300.0, kResolution, 0.0, "omni"),
                      2.4, 2.4, 0.02);
}
