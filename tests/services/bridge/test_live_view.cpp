#include "bridge/live_view.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "slamnav/common/grid_message.hpp"

namespace slamnav::bridge {
namespace {

using nlohmann::json;

struct Sent {
  uint32_t channel;
  uint64_t time_ns;
  json payload;
};

class LiveViewTest : public ::testing::Test {
 protected:
  LiveView view{LiveViewConfig{1.0, 1'000'000}, [this](uint32_t c, uint64_t ns, std::string p) {
                  sent.push_back({c, ns, json::parse(p)});
                }};
  std::vector<Sent> sent;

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

TEST_F(LiveViewTest, AMapGoesOutAtMostOncePerPeriodAndTheNewestWhenThePeriodIsOver) {
  view.on_map(map_message(1, 10), 0.0);
  view.on_map(map_message(2, 20), 0.3);
  view.on_map(map_message(3, 30), 0.6);
  view.tick(0.9);
  ASSERT_EQ(on(kMapVisualChannel).size(), 1u);
  view.tick(1.0);
  const auto maps = on(kMapVisualChannel);
  ASSERT_EQ(maps.size(), 2u);
  EXPECT_EQ(maps[0].time_ns, 1000u);
  EXPECT_EQ(maps[1].time_ns, 3000u);  // the map of 2 was superseded while it waited
  view.tick(5.0);
  EXPECT_EQ(on(kMapVisualChannel).size(), 2u);  // nothing new: nothing sent
}

TEST_F(LiveViewTest, AnUnchangedMapIsNotSentAgainAndTheTwoMapsHaveTheirOwnChannels) {
  view.on_map(map_message(1, 10), 0.0);
  view.on_map(map_message(2, 10), 2.0);
  view.on_map(map_message(3, 10, "pathing"), 2.0);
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
    view.on_map(huge, 0.0);
    FAIL() << "a 20000 x 20000 grid was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_map_cells"), std::string::npos) << e.what();
  }
  EXPECT_THROW(view.on_map(map_message(1, 0, "costmap"), 0.0), std::invalid_argument);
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
  EXPECT_EQ(*ids.rbegin(), static_cast<uint32_t>(kNavigationStatusChannel));
}

}  // namespace
}  // namespace slamnav::bridge
