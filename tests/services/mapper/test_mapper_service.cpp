// slamnav-mapper as a process fed by the simulator over LCM, with each method: its pose
// follows the truth, it publishes both maps, saves on SIGTERM, and a restarted mapper resumes
// from the saved map (gmapping and hector refuse to: a saved map holds no particles or grids).
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>

#include "child_process.hpp"
#include "mapper/mapper.hpp"
#include "service_under_sim.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/grid_message.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/pose2.hpp"
#include "slamnav/common/process_stats.hpp"
#include "slamnav/ground_truth_t.hpp"
#include "slamnav/occupancy_grid_t.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "slamnav/service_status_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"
#include "test_lcm_url.hpp"

namespace {

struct Observed {
  std::vector<slamnav::ground_truth_t> truth;
  std::vector<slamnav::pose_estimate_t> poses;
  std::optional<slamnav::occupancy_grid_t> visual, pathing;
  std::optional<slamnav::service_status_t> status;  // the mapper's last while it ran
};

size_t count(const slamnav::OccupancyMap& map, uint8_t value) {
  return static_cast<size_t>(std::count(map.cells().begin(), map.cells().end(), value));
}

// The mapper's last pose is OK and within 5 cm of the truth then (the map frame is where the
// robot started).
void expect_the_last_pose_ok_near_the_truth(const Observed& seen) {
  ASSERT_FALSE(seen.truth.empty());
  ASSERT_FALSE(seen.poses.empty());
  const slamnav::Pose2 start(seen.truth.front().x, seen.truth.front().y, seen.truth.front().theta);
  const auto& last = seen.poses.back();
  const slamnav::ground_truth_t* truth_then = nullptr;
  for (const auto& g : seen.truth)
    if (g.utime <= last.utime) truth_then = &g;
  ASSERT_NE(truth_then, nullptr);
  const slamnav::Pose2 truth =
      start.inverse() * slamnav::Pose2(truth_then->x, truth_then->y, truth_then->theta);
  EXPECT_NEAR(last.x, truth.x, 0.05);
  EXPECT_NEAR(last.y, truth.y, 0.05);
  EXPECT_EQ(last.status, int8_t{slamnav::pose_estimate_t::STATUS_OK});
}

class MapperService : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("slamnav-mapper-svc-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    // 12 s in the office's corridor: forward, a gentle turn, forward.
    std::ofstream(dir_ / "drive.yaml") << "world: office\nduration: 12\ncommands: [5.0, 0.2, 0.0, "
                                          "3.0, 0.2, 0.15, 4.0, 0.2, 0.0]\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Runs the simulator to its end at 4x with a mapper beside it; returns what was heard.
  // `on_odometry` sees each WHEEL_ODOMETRY the simulator sends and may publish on `node`.
  using OdometryTap = std::function<void(slamnav::LcmNode&, const slamnav::wheel_odometry_t&)>;
  // `more_config`: YAML lines added to the mapper's config.
  Observed run(const std::string& url, const std::string& method, OdometryTap on_odometry = {},
               const std::string& more_config = "", int exit_code = 0) {
    const auto config = dir_ / "mapper.yaml";
    std::ofstream(config) << "method: " << method << "\n" << more_config;
    slamnav::LcmNode node("tester", url);
    Observed seen;
    node.subscribe<slamnav::ground_truth_t>(slamnav::channels::kGroundTruth,
                                            [&](const auto& g) { seen.truth.push_back(g); });
    node.subscribe<slamnav::pose_estimate_t>(slamnav::channels::kPoseEstimate,
                                             [&](const auto& p) { seen.poses.push_back(p); });
    node.subscribe<slamnav::occupancy_grid_t>(slamnav::channels::kMapVisual,
                                              [&](const auto& m) { seen.visual = m; });
    if (on_odometry) {
      node.subscribe<slamnav::wheel_odometry_t>(slamnav::channels::kWheelOdometry,
                                                [&](const auto& o) { on_odometry(node, o); });
    }
    node.subscribe<slamnav::occupancy_grid_t>(slamnav::channels::kMapPathing,
                                              [&](const auto& m) { seen.pathing = m; });
    node.subscribe<slamnav::service_status_t>(
        slamnav::channels::kServiceStatus, [&](const auto& s) {
          if (s.name == "mapper" && s.state != slamnav::service_status_t::STATE_STOPPING)
            seen.status = s;
        });
    EXPECT_EQ(slamnav::testing::run_service_under_sim(
                  node, "mapper",
                  {SLAMNAV_BIN_DIR "/slamnav-mapper", "--config", config.string(), "--map-dir",
                   (dir_ / "map").string()},
                  SLAMNAV_BIN_DIR "/slamnav-sim", (dir_ / "drive.yaml").string(), url),
              exit_code);
    return seen;
  }

  // Leaves the first run's observations in `first`.
  void expect_follows_the_truth_publishes_maps_and_resumes(const std::string& method,
                                                           Observed& first);
  // A restart of `method` with resume on refuses to start and leaves the saved map as it was.
  void expect_refuses_to_resume(const std::string& method);

  std::filesystem::path dir_;
};

void MapperService::expect_follows_the_truth_publishes_maps_and_resumes(const std::string& method,
                                                                        Observed& first) {
  const std::string url = slamnav::testing::loopback_lcm_url();
  first = run(url, method);
  ASSERT_GT(first.poses.size(), 80u);
  expect_the_last_pose_ok_near_the_truth(first);
  const auto& last = first.poses.back();
  EXPECT_EQ(last.source, method == "icp" ? "icp" : method);
  ASSERT_TRUE(first.status) << "no SERVICE_STATUS from the mapper";
  EXPECT_EQ(first.status->state, int8_t{slamnav::service_status_t::STATE_OK});
  EXPECT_NE(first.status->detail.find("scans_matched="), std::string::npos) << first.status->detail;
  EXPECT_NE(first.status->detail.find("scans_poor=0"), std::string::npos) << first.status->detail;
  ASSERT_TRUE(first.visual && first.pathing);
  const auto visual = slamnav::from_message(*first.visual);
  const auto pathing = slamnav::from_message(*first.pathing);
  EXPECT_GT(count(visual, slamnav::kCellOccupied), 300u);
  EXPECT_GT(count(pathing, slamnav::kCellOccupied), 3 * count(visual, slamnav::kCellOccupied))
      << "inflated by 30 cm";
  ASSERT_TRUE(std::filesystem::exists(dir_ / "map" / "map.cells")) << "saved at SIGTERM";
  ASSERT_TRUE(std::filesystem::exists(dir_ / "map" / "visual.png"));
  if (method == "gmapping" || method == "hector") return;  // cannot resume: their own tests

  // A restarted mapper starts from the saved map: its first map already holds the first run's.
  const Observed second = run(url, method);
  ASSERT_TRUE(second.visual);
  EXPECT_GE(count(slamnav::from_message(*second.visual), slamnav::kCellOccupied),
            count(visual, slamnav::kCellOccupied));
}

TEST_F(MapperService, IcpFollowsTheTruthPublishesMapsAndResumesAfterARestart) {
  Observed first;
  expect_follows_the_truth_publishes_maps_and_resumes("icp", first);
}

TEST_F(MapperService, GraphFollowsTheTruthPublishesMapsAndResumesAfterARestart) {
  Observed first;
  expect_follows_the_truth_publishes_maps_and_resumes("graph", first);
  ASSERT_TRUE(first.status);
  EXPECT_NE(first.status->detail.find("submaps="), std::string::npos) << first.status->detail;
}

// GMapping saves what icp and graph save, but a map folder holds no particles: a restart with
// resume on refuses to start rather than overwrite the saved map.
TEST_F(MapperService, GmappingFollowsTheTruthPublishesMapsAndKeepsItsSavedMap) {
  Observed first;
  expect_follows_the_truth_publishes_maps_and_resumes("gmapping", first);
  ASSERT_TRUE(first.status);
  EXPECT_NE(first.status->detail.find("filter_updates="), std::string::npos)
      << first.status->detail;
  expect_refuses_to_resume("gmapping");
}

// Hector never reads the odometry the simulator publishes; it saves what the others save, but a
// map folder holds no log-odds grids: a restart with resume on refuses to start.
TEST_F(MapperService, HectorFollowsTheTruthPublishesMapsAndKeepsItsSavedMap) {
  Observed first;
  expect_follows_the_truth_publishes_maps_and_resumes("hector", first);
  ASSERT_TRUE(first.status);
  EXPECT_NE(first.status->detail.find("hector_map_updates="), std::string::npos)
      << first.status->detail;
  expect_refuses_to_resume("hector");
}

// A peer sends NaN odometry for half a second mid-run: a copy of each of the simulator's
// readings from 5 s to 5.5 s with NaN in it, stamped as the reading (so it replaces it as the
// newest). The mapper refuses the scans' NaN priors, says so in its status, and goes on with
// the good odometry after: every pose it publishes stays finite, it ends near the truth and
// OK, and the saved map_from_odom.txt holds numbers.
TEST_F(MapperService, HalfASecondOfNanOdometryFromAPeerIsRefusedAndTheMapperGoesOn) {
  int sent = 0;
  const Observed seen =
      run(slamnav::testing::loopback_lcm_url(), "icp",
          [&](slamnav::LcmNode& node, const slamnav::wheel_odometry_t& reading) {
            if (reading.utime < 5'000'000 || reading.utime >= 5'500'000 || std::isnan(reading.x))
              return;
            slamnav::wheel_odometry_t bad = reading;
            bad.x = bad.y = bad.theta = std::nan("");
            bad.left_distance = bad.right_distance = std::nan("");
            node.publish(slamnav::channels::kWheelOdometry, bad);
            ++sent;
          });
  ASSERT_GT(sent, 10) << "the simulator's odometry never passed 5 s";
  ASSERT_GT(seen.poses.size(), 80u);
  for (const auto& p : seen.poses)
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta))
        << "a pose at " << p.utime << " us is not finite";
  expect_the_last_pose_ok_near_the_truth(seen);
  ASSERT_TRUE(seen.status);
  EXPECT_EQ(seen.status->state, int8_t{slamnav::service_status_t::STATE_OK});
  EXPECT_EQ(seen.status->detail.find("odometry_refused=0"), std::string::npos)
      << "the burst is counted: " << seen.status->detail;
  std::ifstream saved(dir_ / "map" / "map_from_odom.txt");
  double x = NAN, y = NAN, theta = NAN;
  ASSERT_TRUE(saved >> x >> y >> theta) << "map_from_odom.txt holds no three numbers";
  EXPECT_TRUE(std::isfinite(x) && std::isfinite(y) && std::isfinite(theta));
}

// The base driver restarts 9 s into the drive (its odometry silent for 0.6 s, then from zero
// where the robot is then), and the mapper after it: the mapper continues the restarted
// odometry (OdometryStitcher), and the map it saves relates to the odometry as the driver gives
// it now, so the mapper started again (the drive replayed in the restarted driver's frame)
// places its first scan where the robot is. Saved against the first driver's frame, it started
// off by the 9 s driven before the restart (1.7 m and a 0.45 rad turn).
TEST_F(MapperService, AMapperStartedAgainAfterItsBaseRestartedResumesWhereTheRobotIs) {
  constexpr int64_t kSilentFrom = 9'000'000, kBackAt = 9'600'000;
  std::optional<slamnav::wheel_odometry_t> origin;  // the restarted driver's: where it began
  const auto restarted_driver = [&](slamnav::LcmNode& node, const slamnav::wheel_odometry_t& m) {
    if (!origin && m.utime >= kSilentFrom && m.utime < kBackAt) return;  // the driver is down
    if (!origin && m.utime >= kBackAt) origin = m;
    slamnav::wheel_odometry_t out = m;
    if (origin) {
      const slamnav::Pose2 o(origin->x, origin->y, origin->theta);
      const slamnav::Pose2 p = o.inverse() * slamnav::Pose2(m.x, m.y, m.theta);
      out.x = p.x;
      out.y = p.y;
      out.theta = p.theta;
      out.left_distance -= origin->left_distance;
      out.right_distance -= origin->right_distance;
    }
    node.publish(slamnav::channels::kFusedOdometry, out);
  };
  const std::string url = slamnav::testing::loopback_lcm_url();
  const std::string channel = "odometry_channel: FUSED_ODOMETRY\n";  // the tap's here
  const Observed first = run(url, "icp", restarted_driver, channel);
  ASSERT_TRUE(origin) << "the simulator's odometry never passed " << kBackAt << " us";
  expect_the_last_pose_ok_near_the_truth(first);
  const Observed second = run(url, "icp", restarted_driver, channel);
  ASSERT_FALSE(second.poses.empty());
  ASSERT_FALSE(second.truth.empty());
  const auto& p = second.poses.front();
  const slamnav::Pose2 start(second.truth.front().x, second.truth.front().y,
                             second.truth.front().theta);
  const slamnav::ground_truth_t* truth_then = &second.truth.front();
  for (const auto& g : second.truth)
    if (g.utime <= p.utime) truth_then = &g;
  const slamnav::Pose2 truth =
      start.inverse() * slamnav::Pose2(truth_then->x, truth_then->y, truth_then->theta);
  EXPECT_NEAR(p.x, truth.x, 0.1) << "the resumed mapper's first pose";
  EXPECT_NEAR(p.y, truth.y, 0.1) << "the resumed mapper's first pose";
  EXPECT_EQ(p.status, int8_t{slamnav::pose_estimate_t::STATUS_OK});
  expect_the_last_pose_ok_near_the_truth(second);
}

// The map folder turns into a file while the mapper runs (2 s into the drive; it saves every
// second): each save after fails, the mapper says so and is degraded, and at the end
// it saves the map beside the folder and exits 1; the file is left as it was.
TEST_F(MapperService, AMapFolderThatTurnsIntoAFileMidRunIsReportedAndTheMapSavedBesideIt) {
  const auto folder = dir_ / "map";
  int64_t first_utime = 0;
  const Observed seen = run(
      slamnav::testing::loopback_lcm_url(), "icp",
      [&](slamnav::LcmNode&, const slamnav::wheel_odometry_t& o) {
        if (first_utime == 0) first_utime = o.utime;
        if (o.utime - first_utime < 2'000'000 || std::filesystem::is_regular_file(folder)) return;
        std::filesystem::remove_all(folder);
        std::ofstream(folder) << "not a folder\n";
      },
      "save_period: 1\n", 1);
  ASSERT_TRUE(seen.status) << "no SERVICE_STATUS from the mapper";
  EXPECT_EQ(seen.status->state, int8_t{slamnav::service_status_t::STATE_DEGRADED});
  EXPECT_EQ(
      seen.status->last_error.rfind("saving the map into " + folder.string() + " failed: ", 0), 0u)
      << seen.status->last_error;
  const auto rescued = dir_ / ("map.unsaved-" + std::to_string(seen.status->pid));
  ASSERT_TRUE(std::filesystem::exists(rescued / "map.cells"));
  EXPECT_GT(slamnav::mapper::load_map_folder(rescued.string(), slamnav::mapper::MapConfig{})
                .map.reference_size(),
            300u);
  std::ifstream file(folder);
  std::string text;
  std::getline(file, text);
  EXPECT_EQ(text, "not a folder");
}

void MapperService::expect_refuses_to_resume(const std::string& method) {
  const auto saved = std::filesystem::last_write_time(dir_ / "map" / "map.cells");
  slamnav::testing::ChildProcess again(
      {SLAMNAV_BIN_DIR "/slamnav-mapper", "--config", (dir_ / "mapper.yaml").string(), "--map-dir",
       (dir_ / "map").string(), "--lcm-url", slamnav::testing::loopback_lcm_url()},
      true);
  const std::string output = again.read_output_until("cannot resume", 10000);
  EXPECT_NE(again.wait(), 0);
  EXPECT_NE(output.find(method + " cannot resume the map saved in " + (dir_ / "map").string()),
            std::string::npos)
      << output;
  EXPECT_EQ(std::filesystem::last_write_time(dir_ / "map" / "map.cells"), saved);
}

// The furniture room's low box, which the LIDAR's plane passes over: with depth_obstacles on,
// the simulator's depth frames block the pathing map around it; without, it is free there.
TEST_F(MapperService, TheDepthCameraBlocksALowBoxInThePathingMapThatTheLidarMisses) {
  std::ofstream(dir_ / "box.yaml")
      << "world: furniture_room\nstart: [1.0, 1.4, 0.0]\nduration: 6\n"
         "depth_camera: {enabled: true}\ncommands: [3.0, 0.0, 0.0, 3.0, 0.2, 0.0]\n";
  const std::string url = slamnav::testing::loopback_lcm_url();
  for (const bool depth : {true, false}) {
    const auto config = dir_ / "mapper.yaml";
    std::ofstream(config) << "depth_obstacles: {enabled: " << (depth ? "true" : "false") << "}\n";
    slamnav::LcmNode node("tester", url);
    std::optional<slamnav::occupancy_grid_t> pathing, visual;
    std::string detail;
    node.subscribe<slamnav::occupancy_grid_t>(slamnav::channels::kMapVisual,
                                              [&](const auto& m) { visual = m; });
    node.subscribe<slamnav::occupancy_grid_t>(slamnav::channels::kMapPathing,
                                              [&](const auto& m) { pathing = m; });
    node.subscribe<slamnav::service_status_t>(
        slamnav::channels::kServiceStatus, [&](const slamnav::service_status_t& s) {
          if (s.name == "mapper" && s.state != slamnav::service_status_t::STATE_STOPPING)
            detail = s.detail;
        });
    EXPECT_EQ(slamnav::testing::run_service_under_sim(
                  node, "mapper", {SLAMNAV_BIN_DIR "/slamnav-mapper", "--config", config.string()},
                  SLAMNAV_BIN_DIR "/slamnav-sim", (dir_ / "box.yaml").string(), url),
              0);
    ASSERT_TRUE(pathing && visual);
    const auto map = slamnav::from_message(*pathing);
    const auto seen = slamnav::from_message(*visual);
    // The map frame is the start: the box (x 2.6-3.0, y 1.2-1.6) is 1.6-2.0 m ahead.
    const auto& g = map.geometry();
    const slamnav::Cell box = g.world_to_cell({1.8, 0.0});
    const slamnav::Cell before_box = g.world_to_cell({1.45, 0.0});  // 15 cm before it
    ASSERT_TRUE(g.contains(box) && g.contains(before_box));
    // Its cells in the visual map: the faces and the top the camera saw.
    int box_cells_occupied = 0;
    for (double x = 1.625; x < 2.0; x += 0.05) {
      for (double y = -0.175; y < 0.2; y += 0.05) {
        const slamnav::Cell c = seen.geometry().world_to_cell({x, y});
        box_cells_occupied += seen.geometry().contains(c) && seen.at(c) == slamnav::kCellOccupied;
      }
    }
    if (depth) {
      EXPECT_EQ(map.at(box), slamnav::kCellOccupied);
      EXPECT_GE(box_cells_occupied, 4) << "in the visual map, for the crash check";
      EXPECT_EQ(map.at(before_box), slamnav::kCellOccupied) << "within the robot's radius";
      EXPECT_NE(detail.find("depth frames"), std::string::npos) << detail;
      std::printf("with depth: %s\n", detail.c_str());
    } else {
      EXPECT_EQ(map.at(box), slamnav::kCellFree) << "the LIDAR saw the floor beyond it";
      EXPECT_EQ(box_cells_occupied, 0);
      EXPECT_EQ(detail.find("depth frames"), std::string::npos) << detail;
    }
  }
}

}  // namespace
