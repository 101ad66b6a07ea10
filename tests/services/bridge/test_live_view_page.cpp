// The live view end to end: simulator, mapper and bridge as processes on a loopback LCM
// network of the test's own, the bridge's page in headless Chromium, and the screenshot
// checked against the simulated world (the small room: walls on x = 0, x = 6, y = 0, y = 4,
// a V from (3, 2.6) down to (3.8, 1.8) and up to (4.6, 2.6);
// the robot standing at its start, which the mapper takes as the map's origin pose).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "child_process.hpp"
#include "devtools_client.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/pose2.hpp"
#include "slamnav/ground_truth_t.hpp"
#include "slamnav/navigation_command_t.hpp"
#include "slamnav/service_status_t.hpp"
#include "test_lcm_url.hpp"

namespace slamnav::testing {
namespace {

struct Pixel {
  int b, g, r;
};

Pixel pixel_at(const cv::Mat& image, int x, int y) {
  const auto p = image.at<cv::Vec3b>(y, x);
  return {p[0], p[1], p[2]};
}

// Whether a pixel within `radius` of (x, y) is black: a wall cell not covered by a scan dot.
bool dark_near(const cv::Mat& image, int x, int y, int radius) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int px = x + dx, py = y + dy;
      if (px < 0 || py < 0 || px >= image.cols || py >= image.rows) continue;
      const Pixel p = pixel_at(image, px, py);
      if (p.r < 60 && p.g < 60 && p.b < 60) return true;
    }
  return false;
}

TEST(LiveViewPage, WallsAndRobotWhereTheWorldHasThemAClickSendsGoAndItReconnects) {
  const std::string bin = SLAMNAV_BIN_DIR;
  const std::string url = loopback_lcm_url();
  LcmNode node("test", url);
  int bridge_port = 0;
  ground_truth_t truth{};
  bool have_truth = false;
  node.subscribe<service_status_t>(channels::kServiceStatus, [&](const service_status_t& s) {
    std::smatch m;
    if (s.name == "bridge" && std::regex_search(s.detail, m, std::regex("port=([0-9]+)")))
      bridge_port = std::stoi(m[1]);
  });
  node.subscribe<ground_truth_t>(channels::kGroundTruth, [&](const ground_truth_t& g) {
    truth = g;
    have_truth = true;
  });
  const std::string map_dir = ::testing::TempDir() + "/live_view_page_map";
  const std::vector<std::string> common = {"--lcm-url", url, "--log-level", "warn"};
  auto with = [&](std::vector<std::string> argv) {
    argv.insert(argv.end(), common.begin(), common.end());
    return argv;
  };
  ChildProcess sim(with({bin + "/slamnav-sim", "--direct", "--world", "small_room"}));
  ChildProcess mapper(
      with({bin + "/slamnav-mapper", "--initial-pose", "1", "1", "0", "--map-dir", map_dir}));
  ChildProcess bridge(with({bin + "/slamnav-bridge", "--listen", "127.0.0.1:0"}));
  const int64_t deadline = monotonic_us() + 20'000'000;
  while ((bridge_port == 0 || !have_truth) && monotonic_us() < deadline) node.spin_once(20);
  ASSERT_NE(bridge_port, 0) << "the bridge never reported its port";

  HeadlessBrowser browser(1000, 600);
  browser.open("http://127.0.0.1:" + std::to_string(bridge_port) + "/");
  // Three maps drawn: the room seen from the start, with the pose and a scan on it.
  const bool drawn = browser.wait_until(
      "slamnavView.connected && slamnavView.mapsDrawn >= 3 && slamnavView.pose", 60.0);
  for (const auto& line : browser.console()) ADD_FAILURE() << "page console: " << line;
  ASSERT_TRUE(drawn) << "the page never drew the map";
  for (int i = 0; i < 10; ++i) node.spin_once(10);

  // Behind the robot's centre: its heading is drawn as a white line from the centre forward.
  const Eigen::Vector2d behind =
      Pose2(truth.x, truth.y, truth.theta).transform(Eigen::Vector2d(-0.15, 0.0));
  const nlohmann::json points = browser.evaluate(
      "[[3, 0], [0, 2], [2, 4], [6, 1], [3.4, 2.2], [2, 1.5]].map(([x, y]) => "
      "slamnavView.worldToScreen(x, y))"
      ".concat([slamnavView.worldToScreen(" +
      std::to_string(behind.x()) + ", " + std::to_string(behind.y()) + ")])");
  const std::string png = browser.screenshot();
  const std::string shot = ::testing::TempDir() + "/live-view.png";
  std::ofstream(shot, std::ios::binary) << png;
  const cv::Mat image =
      cv::imdecode(std::vector<uint8_t>(png.begin(), png.end()), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  std::printf("screenshot: %s (%d x %d)\n", shot.c_str(), image.cols, image.rows);
  const auto at = [&](int i) {
    return std::pair<int, int>(static_cast<int>(std::lround(points[i][0].get<double>())),
                               static_cast<int>(std::lround(points[i][1].get<double>())));
  };
  // The four walls, and the middle of the V's left arm (which tells an upside-down map).
  for (int i = 0; i < 5; ++i) {
    const auto [x, y] = at(i);
    EXPECT_TRUE(dark_near(image, x, y, 3))
        << "no dark wall pixel near wall point " << i << " at (" << x << ", " << y << ")";
  }
  const auto [fx, fy] = at(5);
  EXPECT_FALSE(dark_near(image, fx, fy, 3)) << "the free floor at (2, 1.5) is drawn dark";
  const Pixel floor = pixel_at(image, fx, fy);
  EXPECT_GT(floor.r + floor.g + floor.b, 3 * 200) << "the free floor is not light";
  const auto [rx, ry] = at(6);
  const Pixel robot = pixel_at(image, rx, ry);  // the robot's marker: #1565c0
  EXPECT_NEAR(robot.r, 0x15, 40);
  EXPECT_NEAR(robot.g, 0x65, 40);
  EXPECT_NEAR(robot.b, 0xc0, 40);

  // A click on the free floor sends `go` there, through the bridge, as navigation_command_t.
  std::vector<navigation_command_t> commands;
  node.subscribe<navigation_command_t>(
      channels::kNavigationCommand, [&](const navigation_command_t& c) { commands.push_back(c); });
  browser.click(points[5][0].get<double>(), points[5][1].get<double>());
  const int64_t command_deadline = monotonic_us() + 10'000'000;
  while (commands.empty() && monotonic_us() < command_deadline) node.spin_once(20);
  ASSERT_EQ(commands.size(), 1u) << "the click sent no command";
  EXPECT_EQ(commands[0].command, +navigation_command_t::COMMAND_GO_TO);
  EXPECT_NEAR(commands[0].x, 2.0, 0.05);  // within a pixel or two of (2, 1.5)
  EXPECT_NEAR(commands[0].y, 1.5, 0.05);

  // Without its bridge the page says so, and it reconnects to a new one on the same port.
  EXPECT_EQ(bridge.stop(SIGTERM), 0);
  EXPECT_TRUE(browser.wait_until(
      "!slamnavView.connected && "
      "document.getElementById('connection').textContent.startsWith('disconnected')",
      10.0));
  const int draws_before = browser.evaluate("slamnavView.mapsDrawn").get<int>();
  ChildProcess again(
      with({bin + "/slamnav-bridge", "--listen", "127.0.0.1:" + std::to_string(bridge_port)}));
  EXPECT_TRUE(browser.wait_until(
      "slamnavView.connected && slamnavView.mapsDrawn > " + std::to_string(draws_before), 30.0));
  EXPECT_EQ(again.stop(SIGTERM), 0);
  EXPECT_EQ(mapper.stop(SIGTERM), 0);
  sim.stop(SIGTERM);
}

}  // namespace
}  // namespace slamnav::testing
