#include "bridge/live_view.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <set>

#include "slamnav/common/grid_message.hpp"

namespace slamnav::bridge {
namespace {

using nlohmann::json;

struct Sent {
  uint32_t channel;
  uint64_t time_ns;
  json payload;
};

LiveViewConfig test_config() {
  LiveViewConfig config;
  config.max_map_rate = 1.0;
  config.max_stream_rate = 10.0;
  config.max_map_cells = 1'000'000;
  return config;
}

class LiveViewTest : public ::testing::Test {
 protected:
  double now = 0.0;
  std::set<uint32_t> unwanted;
  std::vector<Sent> sent;
  LiveView view{test_config(),
                {[this](uint32_t c, uint64_t ns, std::string p) {
                   sent.push_back({c, ns, json::parse(p)});
                 },
                 [this](uint32_t c) { return unwanted.count(c) == 0; }, [this] { return now; }}};

  std::vector<Sent> on(uint32_t channel) const {
    std::vector<Sent> out;
    for (const auto& s : sent)
      if (s.channel == channel) out.push_back(s);
    return out;
  }
};

occupancy_grid_t map_message(int64_t utime, uint8_t first_cell,
                             const std::string& kind = "visual") {
  OccupancyMap map(GridGeometry(0.1, {0.0, 0.0}, 4, 4), kCellUnknown);
  map.cells()[0] = first_cell;
  return to_message(map, kind, utime);
}

TEST_F(LiveViewTest, MapsGoOutAtTheRateWithBurstsOfTwoAndTheNewestWhenTheRateAllows) {
  view.on_map(map_message(1, 10));
  now = 0.1;
  view.on_map(map_message(2, 20));  // a little early: the burst lets it through
  now = 0.3;
  view.on_map(map_message(3, 30));
  now = 0.6;
  view.on_map(map_message(4, 40));
  view.tick();
  ASSERT_EQ(on(kMapVisualChannel).size(), 2u);
  ASSERT_TRUE(view.seconds_until_map_due().has_value());
  EXPECT_NEAR(*view.seconds_until_map_due(), 0.4, 1e-9);  // 0.6 credits at 0.6 s, 1 Hz
  now = 1.0;  // one credit again after 1 s at 1 Hz (0.9 s refilled since 0.1 plus 0.1 left)
  EXPECT_NEAR(*view.seconds_until_map_due(), 0.0, 1e-9);
  view.tick();
  EXPECT_FALSE(view.seconds_until_map_due().has_value());  // nothing held back
  const auto maps = on(kMapVisualChannel);
  ASSERT_EQ(maps.size(), 3u);
  EXPECT_EQ(maps[0].time_ns, 1000u);
  EXPECT_EQ(maps[1].time_ns, 2000u);
  EXPECT_EQ(maps[2].time_ns, 4000u);  // the map of 3 was superseded while it waited
  now = 5.0;
  view.tick();
  EXPECT_EQ(on(kMapVisualChannel).size(), 3u);  // nothing new: nothing sent
}

TEST_F(LiveViewTest, OverAMinuteOfMapsAtTenASecondAtMostTheRatePlusTheBurstGoOut) {
  for (int i = 0; i < 600; ++i) {
    now = i * 0.1;
    view.on_map(map_message(i, static_cast<uint8_t>(i % 100)));
    view.tick();
  }
  const size_t maps = on(kMapVisualChannel).size();
  EXPECT_LE(maps, 62u);  // 60 s at 1 Hz plus the burst of two
  EXPECT_GE(maps, 59u);
}

TEST_F(LiveViewTest, AnUnchangedMapIsNotSentAgainAndTheTwoMapsHaveTheirOwnChannels) {
  view.on_map(map_message(1, 10));
  now = 2.0;
  view.on_map(map_message(2, 10));
  view.on_map(map_message(3, 10, "pathing"));
  EXPECT_EQ(on(kMapVisualChannel).size(), 1u);
  EXPECT_EQ(on(kMapPathingChannel).size(), 1u);
  EXPECT_EQ(view.maps_unchanged(), 1u);
  EXPECT_EQ(view.maps_sent(), 2u);
}

TEST_F(LiveViewTest, AGridOverTheCellLimitOrOfAnUnknownKindIsRefused) {
  occupancy_grid_t huge{};
  huge.kind = "visual";
  huge.resolution = 0.05f;
  huge.width = 20000;
  huge.height = 20000;
  huge.encoding = occupancy_grid_t::ENCODING_ZLIB;
  huge.ndata = 4;
  huge.data.assign(4, 0);
  try {
    view.on_map(huge);
    FAIL() << "a 20000 x 20000 grid was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_map_cells"), std::string::npos) << e.what();
  }
  EXPECT_THROW(view.on_map(map_message(1, 0, "costmap")), std::invalid_argument);
  EXPECT_TRUE(sent.empty());
}

TEST_F(LiveViewTest, APoseComesWithTheTransformsFromTheOdometryAtItsTime) {
  wheel_odometry_t odom{};
  odom.utime = 0;
  view.on_odometry(odom);
  odom.utime = 100'000;
  odom.x = 1.0;
  view.on_odometry(odom);
  pose_estimate_t pose{};
  pose.utime = 50'000;
  pose.x = 5.0;
  pose.y = 5.0;
  view.on_pose(pose);
  ASSERT_EQ(on(kPoseChannel).size(), 1u);
  EXPECT_DOUBLE_EQ(on(kPoseChannel)[0].payload["pose"]["position"]["x"], 5.0);
  const auto tf = on(kTransformsChannel);
  ASSERT_EQ(tf.size(), 1u);
  const json& map_to_odom = tf[0].payload["transforms"][0]["translation"];
  EXPECT_NEAR(map_to_odom["x"].get<double>(), 4.5, 1e-9);  // odometry at 0.05 s: x = 0.5
  EXPECT_NEAR(map_to_odom["y"].get<double>(), 5.0, 1e-9);
}

TEST_F(LiveViewTest, ScansGoOutAtMostAtTheStreamRateAndNotAtAllWhenNoClientWantsThem) {
  laser_scan_t scan{};
  for (int i = 0; i < 100; ++i) {  // 100 scans over 1 s: a simulation at 10x
    now = i * 0.01;
    scan.utime = i;
    view.on_scan(scan);
  }
  EXPECT_EQ(on(kScanChannel).size(), 10u);  // 10 a second
  unwanted.insert(kScanChannel);
  now = 10.0;
  view.on_scan(scan);
  EXPECT_EQ(on(kScanChannel).size(), 10u);
}

TEST(LiveViewChannels, EveryChannelHasItsOwnIdTopicAndASchema) {
  const auto channels = live_view_channels();
  std::set<uint32_t> ids;
  std::set<std::string> topics;
  for (const auto& c : channels) {
    ids.insert(c.channel.id);
    topics.insert(c.channel.topic);
    EXPECT_FALSE(json::parse(c.channel.schema).empty()) << c.channel.topic;
  }
  EXPECT_EQ(ids.size(), channels.size());
  EXPECT_EQ(topics.size(), channels.size());
  EXPECT_EQ(*ids.rbegin(), static_cast<uint32_t>(kFrontiersChannel));
}

}  // namespace
}  // namespace slamnav::bridge
