// The offline tools as a user runs them: fixed command lines, files out, clear errors; and a
// converted log replayed with lcm-logplayer gives the same offline trajectory as the file.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "evaluation/metrics.hpp"
#include "evaluation/readers.hpp"
#include "evaluation/trajectory_io.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/velocity_command_t.hpp"
#include "test_lcm_url.hpp"
#include "wait_for.hpp"

namespace {

const std::string kBin = SLAMNAV_BIN_DIR;
const std::string kData = SLAMNAV_DATASETS;

struct Run {
  int code;
  std::string output;
};

Run run(std::vector<std::string> argv) {
  slamnav::testing::ChildProcess p(std::move(argv), true);
  Run r;
  r.output = p.read_output(60000);
  r.code = p.wait();
  return r;
}

std::string temp_dir() {
  char pattern[] = "/tmp/slamnav-tools-XXXXXX";
  return mkdtemp(pattern);
}

void expect_same(const slamnav::eval::Trajectory& a, const slamnav::eval::Trajectory& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].utime, b[i].utime) << i;
    ASSERT_DOUBLE_EQ(a[i].pose.x, b[i].pose.x) << i;
    ASSERT_DOUBLE_EQ(a[i].pose.y, b[i].pose.y) << i;
    ASSERT_DOUBLE_EQ(a[i].pose.theta, b[i].pose.theta) << i;
  }
}

}  // namespace

TEST(OfflineTool, WritesTrajectoryAndStats) {
  if (!std::filesystem::exists(kData)) GTEST_SKIP();
  const std::string out = temp_dir() + "/intel";
  const auto r = run({kBin + "/slamnav-offline", "--method", "odometry", "--input",
                      kData + "/carmen-corrected/intel-corrected.log.gz", "--out", out});
  ASSERT_EQ(r.code, 0) << r.output;
  const auto t = slamnav::eval::read_trajectory(out + "/trajectory.txt");
  EXPECT_EQ(t.size(), 910u);
  EXPECT_EQ(t.front().utime, 32'906'800) << "the log's ipc_timestamp";
  std::ifstream stats_file(out + "/stats.json");
  const auto stats = nlohmann::json::parse(stats_file);
  EXPECT_EQ(stats["scans"], 910);
  EXPECT_EQ(stats["skipped_lines"], 0);
  EXPECT_GT(stats["data_duration_s"].get<double>(), 2600.0);
  for (const char* key : {"wall_time_s", "peak_rss_mb", "per_scan_ms"})
    EXPECT_TRUE(stats.contains(key)) << key;
  EXPECT_TRUE(stats["per_scan_ms"].contains("p95"));
}

// Örebro's scans are all stamped 0: its times say nothing of how far apart two scans are, so its
// odometry steps (up to 3 m) must not be judged by speed over them. Before, every one over 1 m
// was refused and icp's ATE was 17.9 m.
TEST(OfflineTool, ALogWithABrokenClockIsMappedFromItsOdometry) {
  if (!std::filesystem::exists(kData)) GTEST_SKIP();
  const std::string log = kData + "/carmen-corrected/orebro-corrected.log.gz";
  const std::string out = temp_dir() + "/orebro";
  const auto r = run({kBin + "/slamnav-offline", "--method", "icp", "--input", log, "--out", out});
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("the scans' clock is broken"), std::string::npos) << r.output;
  const auto by_index = [](slamnav::eval::Trajectory t) {
    for (size_t i = 0; i < t.size(); ++i) t[i].utime = static_cast<int64_t>(i);
    return t;
  };
  const auto estimate = by_index(slamnav::eval::read_trajectory(out + "/trajectory.txt"));
  const auto reference = by_index(slamnav::eval::read_dataset(log).reference);
  ASSERT_EQ(estimate.size(), reference.size());
  EXPECT_LT(slamnav::eval::absolute_trajectory_error(estimate, reference).rmse_m, 1.0);
}

TEST(OfflineTool, UnknownMethodListsTheKnownOnesAndBadInputsAreOneLine) {
  const auto dir = temp_dir();
  auto r = run({kBin + "/slamnav-offline", "--method", "magic", "--input", "x", "--out", dir});
  EXPECT_NE(r.code, 0);
  for (const char* m :
       {"known methods:", "odometry", "icp-pcl", "fastslam1", "fastslam2", "simpleslam"}) {
    EXPECT_NE(r.output.find(m), std::string::npos) << m << " in " << r.output;
  }
  std::ofstream(dir + "/bad.yaml") << "odometry_noise:\n  sead: 3\n";
  r = run({kBin + "/slamnav-offline", "--method", "odometry", "--input", "x", "--config",
           dir + "/bad.yaml", "--out", dir});
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("unknown key 'odometry_noise.sead'"), std::string::npos) << r.output;
  std::ofstream(dir + "/text.log") << "just some text\n";
  r = run({kBin + "/slamnav-offline", "--method", "odometry", "--input", dir + "/text.log", "--out",
           dir});
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("not a log slamnav can read"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

// A scan-matching method on a log with odometry but no scans (a landmark log, or a log cut
// short) is refused with the reason, not run into a trajectory that never left the start.
TEST(OfflineTool, AScanMethodOnALogWithoutScansIsRefused) {
  const auto dir = temp_dir();
  std::ofstream log(dir + "/odometry-only.log");
  for (int i = 0; i < 20; ++i)
    log << "ODOM " << 0.1 * i << " 0 0 0.1 0 0 " << 1000.0 + i << " host " << 1000.0 + i << "\n";
  log.close();
  for (const char* method : {"icp", "graph", "gmapping", "hector"}) {
    const auto r = run({kBin + "/slamnav-offline", "--method", method, "--input",
                        dir + "/odometry-only.log", "--out", dir + "/out"});
    EXPECT_NE(r.code, 0) << method;
    EXPECT_NE(r.output.find("odometry-only.log: no laser scans, and method " + std::string(method) +
                            " localises by matching them"),
              std::string::npos)
        << r.output;
  }
  const auto r = run({kBin + "/slamnav-offline", "--method", "odometry", "--input",
                      dir + "/odometry-only.log", "--out", dir + "/out"});
  EXPECT_EQ(r.code, 0) << "dead reckoning needs no scans: " << r.output;
}

TEST(EvalTool, RelationsOnTheReferenceAreZeroAndJsonHasTheKeys) {
  const auto dir = temp_dir();
  slamnav::eval::Trajectory ref;
  for (int i = 0; i < 50; ++i) ref.push_back({i * 200'000LL, {0.1 * i, 0.01 * i * i, 0.02 * i}});
  slamnav::eval::write_trajectory(dir + "/ref.txt", ref);
  auto r = run({kBin + "/slamnav-eval", "make-relations", "--reference", dir + "/ref.txt", "--out",
                dir + "/rel.txt"});
  ASSERT_EQ(r.code, 0) << r.output;
  r = run({kBin + "/slamnav-eval", "relations", "--trajectory", dir + "/ref.txt", "--relations",
           dir + "/rel.txt"});
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("relations: "), std::string::npos) << r.output;
  r = run({kBin + "/slamnav-eval", "relations", "--trajectory", dir + "/ref.txt", "--relations",
           dir + "/rel.txt", "--json"});
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["matched"], j["total"]);
  EXPECT_DOUBLE_EQ(j["translational_error_m"]["mean"].get<double>(), 0.0);
  EXPECT_TRUE(j["rotational_error_deg"].contains("std"));
  EXPECT_TRUE(j["squared"].is_object());
  r = run({kBin + "/slamnav-eval", "ate", "--trajectory", dir + "/ref.txt", "--reference",
           dir + "/ref.txt", "--json"});
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.output)["rmse_m"].get<double>(), 0.0) << r.output;
}

TEST(EvalTool, ScoresOverNothingAreErrorsNotZeros) {
  const auto dir = temp_dir();
  slamnav::eval::Trajectory ref, later;
  for (int i = 0; i < 50; ++i) {
    ref.push_back({i * 200'000LL, {0.1 * i, 0.0, 0.0}});
    later.push_back({1'000'000'000LL + i * 200'000LL, {0.1 * i, 0.0, 0.0}});  // another clock
  }
  slamnav::eval::write_trajectory(dir + "/ref.txt", ref);
  slamnav::eval::write_trajectory(dir + "/later.txt", later);
  auto r = run({kBin + "/slamnav-eval", "make-relations", "--reference", dir + "/ref.txt", "--out",
                dir + "/rel.txt"});
  ASSERT_EQ(r.code, 0) << r.output;
  r = run({kBin + "/slamnav-eval", "relations", "--trajectory", dir + "/later.txt", "--relations",
           dir + "/rel.txt"});
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("none of the"), std::string::npos) << r.output;
  r = run({kBin + "/slamnav-eval", "ate", "--trajectory", dir + "/later.txt", "--reference",
           dir + "/ref.txt"});
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("none of the 50 poses"), std::string::npos) << r.output;
  // Half the poses on the reference's clock: scored, with a warning.
  slamnav::eval::Trajectory part(ref.begin(), ref.begin() + 20);
  part.insert(part.end(), later.begin(), later.begin() + 30);
  slamnav::eval::write_trajectory(dir + "/part.txt", part);
  r = run({kBin + "/slamnav-eval", "ate", "--trajectory", dir + "/part.txt", "--reference",
           dir + "/ref.txt"});
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("only 20 of 50 poses matched"), std::string::npos) << r.output;
}

TEST(OfflineTool, AStatsFileThatCannotBeWrittenIsAnError) {
  if (!std::filesystem::exists(kData)) GTEST_SKIP();
  const auto dir = temp_dir();
  std::filesystem::create_directories(dir + "/out/stats.json");  // in the way of the file
  const auto r = run({kBin + "/slamnav-offline", "--method", "odometry", "--input",
                      kData + "/rplidar-a1-slambot/data_24JUL14_14m.log.gz", "--out", dir + "/out",
                      "--log-level", "warn"});
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("stats.json"), std::string::npos) << r.output;
}

TEST(LogPoses, GarbageOrALogWithoutPosesIsAnErrorNotAnEmptyTrajectory) {
  const auto dir = temp_dir();
  std::ofstream(dir + "/garbage.lcm") << "this is not an LCM log";
  auto r = run(
      {kBin + "/slamnav-log", "poses", "--input", dir + "/garbage.lcm", "--out", dir + "/t.txt"});
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("no LCM event could be read"), std::string::npos) << r.output;
  {
    lcm::LogFile log(dir + "/other.lcm", "w");
    lcm::LogEvent e{};
    char data[4] = {1, 2, 3, 4};
    e.channel = "WHEEL_ODOMETRY";
    e.datalen = 4;
    e.data = data;
    log.writeEvent(&e);
  }
  r = run({kBin + "/slamnav-log", "poses", "--input", dir + "/other.lcm", "--out", dir + "/t.txt"});
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("no pose_estimate_t on POSE_ESTIMATE (1 events read"), std::string::npos)
      << r.output;
}

TEST(LogConvert, ReplayedWithLcmLogplayerGivesTheSameOfflineTrajectory) {
  if (!std::filesystem::exists(kData)) GTEST_SKIP();
  const auto dir = temp_dir();
  const std::string input = kData + "/rplidar-a1-slambot/data_24JUL14_14m.log.gz";
  ASSERT_EQ(
      run({kBin + "/slamnav-log", "convert", "--input", input, "--out", dir + "/run.lcm"}).code, 0);
  ASSERT_EQ(run({kBin + "/slamnav-offline", "--method", "odometry", "--input", input, "--out",
                 dir + "/file"})
                .code,
            0);
  ASSERT_EQ(run({kBin + "/slamnav-offline", "--method", "odometry", "--input", dir + "/run.lcm",
                 "--out", dir + "/lcm"})
                .code,
            0);
  const auto from_file = slamnav::eval::read_trajectory(dir + "/file/trajectory.txt");
  expect_same(slamnav::eval::read_trajectory(dir + "/lcm/trajectory.txt"), from_file);

  // Replay it live at 10x and record it as a user would. (LCM 1.3.1's lcm-logger lists -l
  // in its help but only accepts --lcm-url=.)
  const std::string url = slamnav::testing::loopback_lcm_url();
  const std::string recorded_path = dir + "/recorded.lcm";
  slamnav::testing::ChildProcess logger({"/usr/bin/lcm-logger", "-q", "-f", "--flush-interval=10",
                                         "--lcm-url=" + url, recorded_path});
  const auto recorded = [&]() -> std::pair<size_t, size_t> {  // (events, scans) on disk
    try {
      const auto d = slamnav::eval::read_lcm_log(recorded_path);
      return {d.report.lines, d.scan_count()};
    } catch (const slamnav::eval::ReadError&) {
      return {0, 0};
    }
  };
  // lcm-logger writes an event to disk only once a later one arrives (after its flush
  // interval), so probes keep coming while we wait for it.
  slamnav::LcmNode probe("probe", url);
  const auto probe_until = [&](auto done) {
    return slamnav::testing::wait_for(
        [&] {
          probe.publish("PROBE", slamnav::velocity_command_t{});
          return done();
        },
        20.0);
  };
  ASSERT_TRUE(probe_until([&] { return recorded().first > 0; })) << "the logger is not recording";
  slamnav::testing::ChildProcess player(
      {"/usr/bin/lcm-logplayer", "--speed=10", "--lcm-url=" + url, dir + "/run.lcm"});
  ASSERT_EQ(player.wait(), 0);
  const size_t expected = from_file.size();
  ASSERT_TRUE(probe_until([&] { return recorded().second >= expected; }))
      << recorded().second << " scans recorded";
  EXPECT_EQ(logger.stop(SIGINT), 0);
  ASSERT_EQ(run({kBin + "/slamnav-offline", "--method", "odometry", "--input", recorded_path,
                 "--out", dir + "/replayed"})
                .code,
            0);
  expect_same(slamnav::eval::read_trajectory(dir + "/replayed/trajectory.txt"), from_file);
}
