// The thesis's accuracy tests on simulated runs, end to end through the tools a user runs:
// slamnav-sim writes an LCM log, slamnav-offline runs the mapper over it, and the results
// are compared with the simulator's truth.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "child_process.hpp"
#include "evaluation/map_accuracy.hpp"
#include "evaluation/metrics.hpp"
#include "evaluation/trajectory_io.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/occupancy_map.hpp"
#include "slamnav/common/pose2.hpp"
#include "slamnav/common/process_stats.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "slamnav/service_status_t.hpp"
#include "test_lcm_url.hpp"

namespace {

namespace fs = std::filesystem;
using slamnav::testing::ChildProcess;

class MapperScenario : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("slamnav-mapper-scenario-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Simulates the scenario as fast as possible into run.lcm, then runs `method` over it with
  // the map frame set to the world's (initial_pose = the scenario's start).
  void simulate(const std::string& scenario) {
    ChildProcess sim({SLAMNAV_BIN_DIR "/slamnav-sim", "--direct", "--speed", "0", "--config",
                      scenario, "--log", (dir_ / "run.lcm").string(), "--out",
                      (dir_ / "sim").string(), "--lcm-url", slamnav::testing::loopback_lcm_url(),
                      "--log-level", "warn"});
    ASSERT_EQ(sim.wait(), 0);
  }
  fs::path run_method(const std::string& method, const std::vector<double>& start) {
    const fs::path out = dir_ / method;
    std::ofstream(dir_ / "offline.yaml") << "mapper:\n  initial_pose: [" << start[0] << ", "
                                         << start[1] << ", " << start[2] << "]\n";
    ChildProcess run({SLAMNAV_BIN_DIR "/slamnav-offline", "--method", method, "--input",
                      (dir_ / "run.lcm").string(), "--config", (dir_ / "offline.yaml").string(),
                      "--out", out.string(), "--log-level", "warn"});
    EXPECT_EQ(run.wait(), 0);
    return out;
  }
  fs::path dir_;
};

struct StopErrors {
  double mean = 0.0, mean_x = 0.0, mean_y = 0.0, largest = 0.0;
};

// Position errors at the 10 stops of the circle test, in the frame where the robot started
// (every method's map frame starts there, or at `initial_pose`, which is the same place).
StopErrors circle_stop_errors(const fs::path& estimate_file, const fs::path& truth_file,
                              const std::string& label) {
  const auto truth = slamnav::eval::read_trajectory(truth_file.string());
  const auto estimate = slamnav::eval::read_trajectory(estimate_file.string());
  StopErrors s;
  if (truth.empty() || estimate.empty()) {
    ADD_FAILURE() << "no trajectory";
    return s;
  }
  const slamnav::Pose2 start = truth.front().pose;
  const auto first = slamnav::eval::pose_at(estimate, truth.front().utime, 200000);
  // Methods without an initial pose start at the origin: bring them to the start.
  const slamnav::Pose2 frame =
      first && first->translation().norm() < 0.5 ? start : slamnav::Pose2();
  const int64_t t0 = truth.front().utime;
  constexpr int kLaps = 10;
  std::printf("%s:", label.c_str());
  for (int lap = 0; lap < kLaps; ++lap) {
    // The middle of the stop after lap `lap`: 31.416 s per lap, 5 s per stop.
    const int64_t t = t0 + static_cast<int64_t>(((lap + 1) * 31.416 + lap * 5.0 + 2.5) * 1e6);
    const auto e = slamnav::eval::pose_at(estimate, t, 200000);
    const auto g = slamnav::eval::pose_at(truth, t, 200000);
    if (!e || !g) {
      ADD_FAILURE() << "no pose at the stop after lap " << lap + 1;
      return s;
    }
    const slamnav::Pose2 est = frame * *e;
    const double dx = std::abs(est.x - g->x), dy = std::abs(est.y - g->y);
    s.mean_x += dx / kLaps;
    s.mean_y += dy / kLaps;
    s.mean += std::hypot(dx, dy) / kLaps;
    s.largest = std::max(s.largest, std::hypot(dx, dy));
    std::printf(" %.1f/%.1f", dx * 1e3, dy * 1e3);
  }
  std::printf(" mm; mean |dx| %.1f mm, |dy| %.1f mm, largest %.1f mm\n", s.mean_x * 1e3,
              s.mean_y * 1e3, s.largest * 1e3);
  return s;
}

// 10 laps of the 2 m circle with a 5 s stop at the start line after each; a cable on the far side.
TEST_F(MapperScenario, CircleTestErrorAtTheStartLine) {
  simulate(SLAMNAV_SCENARIOS "/circle_10_laps.yaml");
  const fs::path truth = dir_ / "sim" / "ground_truth.txt";
  const auto icp =
      circle_stop_errors(run_method("icp", {2.0, 5.0, 0.0}) / "trajectory.txt", truth, "icp");
  EXPECT_LE(icp.mean, 0.02);
  const auto fs2 = circle_stop_errors(run_method("fastslam2", {2.0, 5.0, 0.0}) / "trajectory.txt",
                                      truth, "fastslam2");
  EXPECT_LE(fs2.mean, 0.03);
  const auto odometry = circle_stop_errors(
      run_method("odometry", {2.0, 5.0, 0.0}) / "trajectory.txt", truth, "odometry");
  EXPECT_LT(fs2.mean, odometry.mean);
  const auto fs1 = circle_stop_errors(run_method("fastslam1", {2.0, 5.0, 0.0}) / "trajectory.txt",
                                      truth, "fastslam1");
  EXPECT_LT(fs2.mean, fs1.mean) << "FastSLAM 2 beats FastSLAM 1 at equal particle count";
  circle_stop_errors(run_method("simpleslam", {2.0, 5.0, 0.0}) / "trajectory.txt", truth,
                     "simpleslam");
}

// The same circle through the live services: slamnav-mapper (ICP) and slamnav-landmarks
// (FastSLAM 2) as processes over LCM while slamnav-sim drives the scenario at 10x; their
// POSE_ESTIMATE streams, as received, must meet the same targets.
TEST_F(MapperScenario, CircleTestThroughTheLiveServices) {
  const std::string url = slamnav::testing::loopback_lcm_url();
  const std::string landmarks_channel = "POSE_ESTIMATE_LANDMARKS";
  std::ofstream(dir_ / "landmarks.yaml") << "pose_channel: " << landmarks_channel << "\n";
  slamnav::LcmNode node("test", url);
  std::set<std::string> up;
  slamnav::eval::Trajectory icp, fs2;
  node.subscribe<slamnav::service_status_t>(
      slamnav::channels::kServiceStatus,
      [&](const slamnav::service_status_t& s) { up.insert(s.name); });
  const auto collect = [](slamnav::eval::Trajectory& into) {
    return [&into](const slamnav::pose_estimate_t& p) {
      into.push_back({p.utime, slamnav::Pose2(p.x, p.y, p.theta)});
    };
  };
  node.subscribe<slamnav::pose_estimate_t>(slamnav::channels::kPoseEstimate, collect(icp));
  node.subscribe<slamnav::pose_estimate_t>(landmarks_channel, collect(fs2));
  ChildProcess mapper({SLAMNAV_BIN_DIR "/slamnav-mapper", "--config",
                       SLAMNAV_DEPLOY "/config/mapper.yaml", "--map-dir", (dir_ / "map").string(),
                       "--initial-pose", "2.0", "5.0", "0.0", "--lcm-url", url, "--log-level",
                       "warn"});
  ChildProcess landmarks({SLAMNAV_BIN_DIR "/slamnav-landmarks", "--config",
                          (dir_ / "landmarks.yaml").string(), "--lcm-url", url, "--log-level",
                          "warn"});
  const int64_t wait_until = slamnav::monotonic_us() + 10'000'000;
  while ((!up.count("mapper") || !up.count("landmarks")) && slamnav::monotonic_us() < wait_until)
    node.spin_once(20);
  ASSERT_TRUE(up.count("mapper") && up.count("landmarks")) << "the services never reported";
  ChildProcess sim({SLAMNAV_BIN_DIR "/slamnav-sim", "--direct", "--config",
                    SLAMNAV_SCENARIOS "/circle_10_laps.yaml", "--speed", "10", "--out",
                    (dir_ / "sim").string(), "--lcm-url", url, "--log-level", "warn"});
  const int64_t deadline = slamnav::monotonic_us() + 120'000'000;
  while (slamnav::monotonic_us() < deadline && sim.running()) node.spin_once(10);
  for (int i = 0; i < 20; ++i) node.spin_once(10);  // what is still in flight
  ASSERT_EQ(sim.wait(), 0);
  EXPECT_EQ(mapper.stop(SIGTERM), 0);
  EXPECT_EQ(landmarks.stop(SIGTERM), 0);
  slamnav::eval::write_trajectory((dir_ / "icp.txt").string(), icp);
  slamnav::eval::write_trajectory((dir_ / "fastslam2.txt").string(), fs2);
  const fs::path truth = dir_ / "sim" / "ground_truth.txt";
  EXPECT_LE(circle_stop_errors(dir_ / "icp.txt", truth, "live icp").mean, 0.02);
  EXPECT_LE(circle_stop_errors(dir_ / "fastslam2.txt", truth, "live fastslam2").mean, 0.03);
}

// The scripted corridor drive: walls 30 m apart in the map within 5 cm of the truth.
TEST_F(MapperScenario, OfficeMapDistancesAreWithinFiveCentimetres) {
  simulate(SLAMNAV_SCENARIOS "/office_drive.yaml");
  const auto out = run_method("icp", {2.0, 15.0, 0.0});
  const auto map = slamnav::load_map((out / "visual.yaml").string());
  const auto errors = slamnav::eval::map_accuracy(
      map, slamnav::eval::read_spans((dir_ / "sim" / "spans.txt").string()));
  int measured = 0;
  double longest = 0.0;
  for (const auto& e : errors) {
    if (!e.measured) continue;  // the drive does not see every room
    ++measured;
    longest = std::max(longest, e.truth);
    std::printf("%-16s truth %.3f m  map %.3f m\n", e.name.c_str(), e.truth, *e.measured);
    EXPECT_LE(std::abs(e.error()), 0.05 + 1e-9) << e.name;
  }
  EXPECT_GE(measured, 3);
  EXPECT_GE(longest, 25.0);
}

}  // namespace
