// slamnav-landmarks as a process fed by the simulator: a pose and a landmark map on every scan.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "service_under_sim.hpp"
#include "slamnav/common/pose2.hpp"
#include "slamnav/ground_truth_t.hpp"
#include "slamnav/landmarks_t.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "test_lcm_url.hpp"

TEST(LandmarksService, PublishesPosesAndLandmarksOnEveryScan) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("slamnav-landmarks-svc-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // A lap of the circle in the office's south-west room (corners all around).
  std::ofstream(dir / "lap.yaml")
      << "world: office\nstart: [2.0, 5.0, 0.0]\nduration: 16\ncommands: [15.7, 0.2, 0.2]\n";
  const std::string url = slamnav::testing::loopback_lcm_url();
  slamnav::LcmNode node("tester", url);
  std::vector<slamnav::pose_estimate_t> poses;
  std::vector<slamnav::landmarks_t> maps;
  std::vector<slamnav::ground_truth_t> truth;
  node.subscribe<slamnav::pose_estimate_t>(slamnav::channels::kPoseEstimate,
                                           [&](const auto& p) { poses.push_back(p); });
  node.subscribe<slamnav::landmarks_t>(slamnav::channels::kLandmarks,
                                       [&](const auto& m) { maps.push_back(m); });
  node.subscribe<slamnav::ground_truth_t>(slamnav::channels::kGroundTruth,
                                          [&](const auto& g) { truth.push_back(g); });
  EXPECT_EQ(slamnav::testing::run_service_under_sim(
                node, "landmarks", {SLAMNAV_BIN_DIR "/slamnav-landmarks"},
                SLAMNAV_BIN_DIR "/slamnav-sim", (dir / "lap.yaml").string(), url),
            0);
  std::filesystem::remove_all(dir);
  ASSERT_GT(poses.size(), 100u);
  ASSERT_EQ(maps.size(), poses.size());
  EXPECT_EQ(poses.back().source, "fastslam2");
  EXPECT_GE(maps.back().nlandmarks, 3);
  EXPECT_EQ(static_cast<size_t>(maps.back().nlandmarks), maps.back().ids.size());
  // Half a lap on: the pose (map frame = the start) is near the truth.
  ASSERT_FALSE(truth.empty());
  const slamnav::Pose2 start(truth.front().x, truth.front().y, truth.front().theta);
  const slamnav::ground_truth_t* then = nullptr;
  for (const auto& g : truth) {
    if (g.utime <= poses.back().utime) then = &g;
  }
  ASSERT_NE(then, nullptr);
  const slamnav::Pose2 rel = start.inverse() * slamnav::Pose2(then->x, then->y, then->theta);
  EXPECT_NEAR(poses.back().x, rel.x, 0.05);
  EXPECT_NEAR(poses.back().y, rel.y, 0.05);
}
