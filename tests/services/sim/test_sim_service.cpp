// slamnav-sim as a process: a constant command over LCM drives the expected arc; odometry
// and scans come at the same rates per simulated second at 10x; SIM_CLOCK says the speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "child_process.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/pose2.hpp"
#include "slamnav/ground_truth_t.hpp"
#include "slamnav/laser_scan_t.hpp"
#include "slamnav/sim_clock_t.hpp"
#include "slamnav/velocity_command_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"
#include "test_lcm_url.hpp"

TEST(SimService, ClosedLoopArcAtTenTimesSpeed) {
  const std::string url = slamnav::testing::loopback_lcm_url();
  slamnav::LcmNode node("tester", url);
  std::vector<slamnav::ground_truth_t> truth;
  std::vector<int64_t> odometry, scans;
  slamnav::sim_clock_t clock{};
  node.subscribe<slamnav::ground_truth_t>(
      slamnav::channels::kGroundTruth,
      [&](const slamnav::ground_truth_t& g) { truth.push_back(g); });
  node.subscribe<slamnav::wheel_odometry_t>(
      slamnav::channels::kWheelOdometry,
      [&](const slamnav::wheel_odometry_t& m) { odometry.push_back(m.utime); });
  node.subscribe<slamnav::laser_scan_t>(
      slamnav::channels::kLidarScan,
      [&](const slamnav::laser_scan_t& s) { scans.push_back(s.utime); });
  node.subscribe<slamnav::sim_clock_t>(slamnav::channels::kSimClock,
                                       [&](const slamnav::sim_clock_t& c) { clock = c; });
  // In the office's south-west room, where a 1 m circle (plus the 0.3 m footprint) clears
  // the desks and walls.
  char pattern[] = "/tmp/slamnav-sim-svc-XXXXXX";
  const std::string scenario = std::string(mkdtemp(pattern)) + "/arc.yaml";
  std::ofstream(scenario) << "world: office\nstart: [2.0, 5.0, 0.0]\n";
  slamnav::testing::ChildProcess sim({SLAMNAV_SIM_BIN, "--direct", "--config", scenario, "--speed",
                                      "10", "--duration", "30", "--lcm-url", url, "--log-level",
                                      "warn"});
  // Command (0.2, 0.2) whenever the simulator's clock moves: a closed loop on its time.
  int64_t last_tick = 0;
  const int64_t deadline = slamnav::monotonic_us() + 20'000'000;
  while (slamnav::monotonic_us() < deadline && clock.utime < 11'000'000) {
    node.spin_once(5);
    if (clock.utime != last_tick) {
      slamnav::velocity_command_t c{};
      c.utime = clock.utime;
      c.v = 0.2;
      c.omega = 0.2;
      node.publish(slamnav::channels::kVelocityCommand, c);
      last_tick = clock.utime;
    }
  }
  ASSERT_GE(clock.utime, 11'000'000) << "the simulation did not run";
  EXPECT_DOUBLE_EQ(clock.speed, 10.0);
  ASSERT_GT(truth.size(), 300u);
  EXPECT_EQ(truth.back().collisions, 0);
  // From 4 s to 11 s simulated, the truth follows a circle of radius v/omega = 1 m.
  const auto at = [&](int64_t t) {
    for (const auto& g : truth)
      if (g.utime >= t) return g;
    return truth.back();
  };
  const auto a = at(4'000'000), b = at(11'000'000);
  const double turned = std::abs(slamnav::wrap_angle(b.theta - a.theta));
  const double chord = std::hypot(b.x - a.x, b.y - a.y);
  EXPECT_NEAR(chord, 2.0 * std::sin(turned / 2.0), 0.02);
  EXPECT_NEAR(turned, 0.2 * (b.utime - a.utime) * 1e-6, 0.05);
  // Rates per simulated second, whatever the speed-up.
  auto per_second = [](const std::vector<int64_t>& t) {
    return (t.size() - 1) / ((t.back() - t.front()) * 1e-6);
  };
  EXPECT_NEAR(per_second(odometry), 50.0, 1.0);
  EXPECT_NEAR(per_second(scans), 10.0, 0.5);
  EXPECT_EQ(sim.stop(SIGTERM), 0);
}
