// slamnav-odometry as a process fed by the simulator's wheels and IMU: a fused reading for
// every wheel reading, its wheel distances the wheels', its heading the gyro's where a wheel
// slips.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "service_under_sim.hpp"
#include "slamnav/common/pose2.hpp"
#include "slamnav/depth_image_t.hpp"
#include "slamnav/ground_truth_t.hpp"
#include "slamnav/service_status_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"
#include "test_lcm_url.hpp"

TEST(OdometryService, FusesTheSimulatedWheelsAndGyroOnEveryWheelReading) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("slamnav-odometry-svc-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // Two laps of the circle over a cable under the outer wheel only, then a stop.
  std::ofstream(dir / "laps.yaml")
      << "world: office\nstart: [2.0, 5.0, 0.0]\nduration: 68\n"
         "cable: {enabled: true, from: [2.0, 7.1], to: [2.0, 7.4], slip: 0.02}\n"
         "imu: {enabled: true}\ncommands: [62.832, 0.2, 0.2, 5.0, 0.0, 0.0]\n";
  const std::string url = slamnav::testing::loopback_lcm_url();
  slamnav::LcmNode node("tester", url);
  std::map<int64_t, slamnav::wheel_odometry_t> wheels, fused;
  std::vector<slamnav::ground_truth_t> truth;
  node.subscribe<slamnav::wheel_odometry_t>(slamnav::channels::kWheelOdometry,
                                            [&](const auto& m) { wheels[m.utime] = m; });
  node.subscribe<slamnav::wheel_odometry_t>(slamnav::channels::kFusedOdometry,
                                            [&](const auto& m) { fused[m.utime] = m; });
  node.subscribe<slamnav::ground_truth_t>(slamnav::channels::kGroundTruth,
                                          [&](const auto& g) { truth.push_back(g); });
  EXPECT_EQ(slamnav::testing::run_service_under_sim(
                node, "odometry", {SLAMNAV_BIN_DIR "/slamnav-odometry"}, SLAMNAV_SIM_BIN,
                (dir / "laps.yaml").string(), url),
            0);
  std::filesystem::remove_all(dir);
  ASSERT_GT(wheels.size(), 3000u);
  EXPECT_GE(fused.size(), wheels.size() * 95 / 100) << "one fused reading per wheel reading";
  for (const auto& [utime, f] : fused) {
    const auto w = wheels.find(utime);
    if (w == wheels.end()) continue;
    ASSERT_EQ(f.left_distance, w->second.left_distance);
    ASSERT_EQ(f.right_distance, w->second.right_distance);
  }
  // At the stop: two slips of 2 cm under one wheel turned the wheels by about 0.077 rad.
  ASSERT_FALSE(truth.empty() || fused.empty());
  const auto& end = fused.rbegin()->second;
  const auto& end_wheels = wheels.rbegin()->second;
  const double true_turn = slamnav::wrap_angle(truth.back().theta - truth.front().theta);
  const double fused_error = std::abs(slamnav::wrap_angle(end.theta - true_turn));
  const double wheel_error = std::abs(slamnav::wrap_angle(end_wheels.theta - true_turn));
  std::printf("after two laps: heading error %.4f rad wheels, %.4f rad fused\n", wheel_error,
              fused_error);
  EXPECT_LT(fused_error, 0.02);
  EXPECT_LT(fused_error, wheel_error);
}

// With visual odometry on and no IMU: the simulator's depth camera in the small room, a lap of
// turns; the service's status counts the frames and the visual turns it used, and one malformed
// frame (sent by the test mid-run) is refused with an error that names the channel.
TEST(OdometryService, TakesTheDepthCamerasVisualTurnsAndRefusesAMalformedFrame) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("slamnav-odometry-vo-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "turns.yaml") << "world: small_room\nstart: [1.3, 1.5, 0.0]\nduration: 20\n"
                                       "depth_camera: {enabled: true}\n"
                                       "commands: [8.0, 0.2, 0.4, 4.0, 0.0, 0.0, 8.0, 0.0, -0.5]\n";
  std::ofstream(dir / "odometry.yaml") << "visual_odometry: {enabled: true}\n";
  const std::string url = slamnav::testing::loopback_lcm_url();
  slamnav::LcmNode node("tester", url);
  bool sent = false;
  node.subscribe<slamnav::wheel_odometry_t>(slamnav::channels::kWheelOdometry, [&](const auto&) {
    if (sent) return;
    slamnav::depth_image_t bad{};
    bad.camera = "broken";
    bad.width = 0;
    node.publish(slamnav::channels::kDepthImage, bad);
    sent = true;
  });
  slamnav::service_status_t last{};
  node.subscribe<slamnav::service_status_t>(slamnav::channels::kServiceStatus, [&](const auto& s) {
    if (s.name == "odometry") last = s;
  });
  EXPECT_EQ(slamnav::testing::run_service_under_sim(
                node, "odometry",
                {SLAMNAV_BIN_DIR "/slamnav-odometry", "--config", (dir / "odometry.yaml").string()},
                SLAMNAV_SIM_BIN, (dir / "turns.yaml").string(), url),
            0);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(sent);
  std::printf("status: %s\n", last.detail.c_str());
  EXPECT_GE(last.error_count, 1);
  EXPECT_NE(last.last_error.find("DEPTH_IMAGE from 'broken' refused"), std::string::npos)
      << last.last_error;
  long frames = 0, used = 0;
  const auto at = last.detail.find("depth frames ");
  ASSERT_NE(at, std::string::npos) << last.detail;
  ASSERT_EQ(std::sscanf(last.detail.c_str() + at, "depth frames %ld, visual turns: %ld used",
                        &frames, &used),
            2)
      << last.detail;
  EXPECT_GT(frames, 100) << "20 s at 10 Hz, less what the last status did not see";
  EXPECT_GT(used, 10);
}
