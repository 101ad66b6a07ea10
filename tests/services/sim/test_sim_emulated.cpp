// The default stack without hardware: slamnav-sim in emulator mode, with the real lidar and
// base services reading its emulated RPLIDAR and ODrive over pseudo-terminals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "child_process.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/ground_truth_t.hpp"
#include "slamnav/laser_scan_t.hpp"
#include "slamnav/sim_clock_t.hpp"
#include "slamnav/velocity_command_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"
#include "test_lcm_url.hpp"
#include "wait_for.hpp"

TEST(SimEmulated, DriversReadTheEmulatedDevicesAndTheRobotFollowsTheMotors) {
  char pattern[] = "/tmp/slamnav-sim-dev-XXXXXX";
  const std::string devices = mkdtemp(pattern);
  const std::string url = slamnav::testing::loopback_lcm_url();
  slamnav::LcmNode node("tester", url);
  std::vector<slamnav::laser_scan_t> scans;
  std::vector<slamnav::wheel_odometry_t> odometry;
  slamnav::ground_truth_t truth{};
  std::vector<slamnav::ground_truth_t> truths;
  slamnav::sim_clock_t clock{};
  node.subscribe<slamnav::laser_scan_t>(
      slamnav::channels::kLidarScan, [&](const slamnav::laser_scan_t& s) { scans.push_back(s); });
  node.subscribe<slamnav::wheel_odometry_t>(
      slamnav::channels::kWheelOdometry,
      [&](const slamnav::wheel_odometry_t& m) { odometry.push_back(m); });
  node.subscribe<slamnav::ground_truth_t>(slamnav::channels::kGroundTruth,
                                          [&](const slamnav::ground_truth_t& g) {
                                            truth = g;
                                            truths.push_back(g);
                                          });
  node.subscribe<slamnav::sim_clock_t>(slamnav::channels::kSimClock,
                                       [&](const slamnav::sim_clock_t& c) { clock = c; });

  slamnav::testing::ChildProcess sim({SLAMNAV_BIN_DIR "/slamnav-sim", "--world", "small_room",
                                      "--devices", devices, "--speed", "2", "--lcm-url", url,
                                      "--log-level", "warn"});
  ASSERT_TRUE(slamnav::testing::wait_for(
      [&] { return std::filesystem::exists(devices + "/ttyACM0"); }, 10.0));
  slamnav::testing::ChildProcess lidar({SLAMNAV_BIN_DIR "/slamnav-lidar", "--device",
                                        devices + "/ttyUSB0", "--lcm-url", url, "--log-level",
                                        "warn"});
  slamnav::testing::ChildProcess base({SLAMNAV_BIN_DIR "/slamnav-base", "--device",
                                       devices + "/ttyACM0", "--lcm-url", url, "--log-level",
                                       "warn"});
  const auto spin_until = [&](auto done, double seconds) {
    return slamnav::testing::wait_for(
        [&] {
          node.spin_once(5);
          return done();
        },
        seconds);
  };
  ASSERT_TRUE(spin_until([&] { return scans.size() >= 3 && odometry.size() >= 10; }, 20.0));
  // The LIDAR service sees the room through the emulator: ~650 samples per turn, in range.
  const auto& scan = scans.back();
  EXPECT_NEAR(scan.nsamples, 650, 40);
  for (float r : scan.ranges) ASSERT_LT(r, 7.3f) << "nothing in the 6 x 4 m room is further";
  EXPECT_GE(scan.utime, 1'000'000) << "stamped with simulated time";

  // Drive forward through the base service; the simulated robot moves with the motors.
  const double x0 = truth.x;
  ASSERT_TRUE(spin_until(
      [&] {
        slamnav::velocity_command_t c{};
        c.utime = clock.utime;
        c.v = 0.2;
        node.publish(slamnav::channels::kVelocityCommand, c);
        return truth.x > x0 + 0.5;
      },
      30.0))
      << "truth x " << truth.x;
  // Odometry and truth at the same simulated time (the two streams arrive independently).
  const auto& last = odometry.back();
  const auto same_time =
      std::min_element(truths.begin(), truths.end(), [&](const auto& a, const auto& b) {
        return std::llabs(a.utime - last.utime) < std::llabs(b.utime - last.utime);
      });
  ASSERT_LT(std::llabs(same_time->utime - last.utime), 50'000);
  EXPECT_NEAR(last.x, same_time->x - 1.0, 0.05) << "odometry from the emulated encoders";
  EXPECT_EQ(truth.collisions, 0);
  EXPECT_EQ(base.stop(SIGTERM), 0);
  EXPECT_EQ(lidar.stop(SIGTERM), 0);
  EXPECT_EQ(sim.stop(SIGTERM), 0);
}
