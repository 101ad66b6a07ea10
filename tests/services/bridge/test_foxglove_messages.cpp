#include "bridge/foxglove_messages.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "base64.hpp"

namespace slamnav::bridge {
namespace {

using nlohmann::json;

double yaw_of(const json& q) {
  return 2.0 * std::atan2(q["z"].get<double>(), q["w"].get<double>());
}

TEST(FoxgloveMessages, Base64MatchesTheRfc4648TestVectors) {
  const auto b64 = [](const std::string& s) {
    return base64(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  };
  EXPECT_EQ(b64(""), "");
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foob"), "Zm9vYg==");
  EXPECT_EQ(b64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
}

TEST(FoxgloveMessages, AGridCarriesEveryCellAtItsPlaceWithUnknownAsMinusOne) {
  OccupancyMap map(GridGeometry(0.05, {-1.0, 2.0}, 7, 3), kCellUnknown);
  map.at({2, 1}) = kCellOccupied;
  map.at({0, 0}) = kCellFree;
  const json grid = json::parse(grid_payload(map, 1'500'000));
  EXPECT_EQ(grid["frame_id"], "map");
  EXPECT_EQ(grid["timestamp"]["sec"], 1);
  EXPECT_EQ(grid["timestamp"]["nsec"], 500'000'000);
  EXPECT_EQ(grid["column_count"], 7);
  EXPECT_EQ(grid["row_stride"], 7);
  EXPECT_DOUBLE_EQ(grid["pose"]["position"]["x"], -1.0);
  EXPECT_DOUBLE_EQ(grid["pose"]["position"]["y"], 2.0);
  EXPECT_DOUBLE_EQ(grid["cell_size"]["x"], 0.05);
  const std::string decoded = testing::decode_base64(grid["data"]);
  const std::vector<uint8_t> cells(decoded.begin(), decoded.end());
  ASSERT_EQ(cells.size(), 21u);
  EXPECT_EQ(cells, map.cells());
  EXPECT_EQ(cells[1 * 7 + 2], kCellOccupied);  // row 1 is the second row from the origin
  EXPECT_EQ(static_cast<int8_t>(cells[5]),
            -1);  // 255 read as int8, ROS's unknown  // 255 read as int8, ROS's unknown
}

laser_scan_t scan_of(std::vector<float> angles, std::vector<float> ranges) {
  laser_scan_t scan{};
  scan.utime = 10;
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  scan.sensor_x = 0.2;
  scan.nsamples = static_cast<int32_t>(angles.size());
  scan.angles = std::move(angles);
  scan.ranges = std::move(ranges);
  scan.quality.assign(scan.angles.size(), 0);
  return scan;
}

TEST(FoxgloveMessages, AScanIsBinnedOnEvenAnglesAndInvalidRangesAreNull) {
  const json m = json::parse(laser_scan_payload(
      scan_of({-1.0f, -0.49f, 0.0f, 0.52f, 1.0f}, {1.0f, 2.0f, NAN, 50.0f, 3.0f})));
  EXPECT_EQ(m["frame_id"], "base_link");
  EXPECT_DOUBLE_EQ(m["pose"]["position"]["x"], 0.2);
  EXPECT_FLOAT_EQ(m["start_angle"].get<float>(), -1.0f);
  EXPECT_FLOAT_EQ(m["end_angle"].get<float>(), 1.0f);
  const json& r = m["ranges"];
  ASSERT_EQ(r.size(), 5u);
  EXPECT_FLOAT_EQ(r[0].get<float>(), 1.0f);
  EXPECT_FLOAT_EQ(r[1].get<float>(), 2.0f);
  EXPECT_TRUE(r[2].is_null());  // NaN
  EXPECT_TRUE(r[3].is_null());  // beyond range_max
  EXPECT_FLOAT_EQ(r[4].get<float>(), 3.0f);
}

TEST(FoxgloveMessages, AScanWithNoFiniteAngleIsAnEmptyScan) {
  const json m = json::parse(laser_scan_payload(scan_of({NAN, NAN}, {1.0f, 1.0f})));
  EXPECT_TRUE(m["ranges"].empty());
}

TEST(FoxgloveMessages, TheTransformsComposeToTheEstimatedPose) {
  const Pose2 odom_from_base(3.0, -1.0, 0.7);
  const Pose2 map_from_base(1.0, 2.0, -0.4);
  const json t = frame_transforms(5, map_from_base * odom_from_base.inverse(), odom_from_base);
  ASSERT_EQ(t["transforms"].size(), 2u);
  const auto pose_of = [](const json& tf) {
    return Pose2(tf["translation"]["x"], tf["translation"]["y"], yaw_of(tf["rotation"]));
  };
  EXPECT_EQ(t["transforms"][0]["parent_frame_id"], "map");
  EXPECT_EQ(t["transforms"][0]["child_frame_id"], "odom");
  EXPECT_EQ(t["transforms"][1]["child_frame_id"], "base_link");
  const Pose2 composed = pose_of(t["transforms"][0]) * pose_of(t["transforms"][1]);
  EXPECT_NEAR(composed.x, map_from_base.x, 1e-9);
  EXPECT_NEAR(composed.y, map_from_base.y, 1e-9);
  EXPECT_NEAR(composed.theta, map_from_base.theta, 1e-9);
}

TEST(FoxgloveMessages, EverySchemaIsAJsonObjectSchemaAndAnUnknownNameIsRefused) {
  for (const char* name :
       {"foxglove.Grid", "foxglove.LaserScan", "foxglove.PoseInFrame", "foxglove.PosesInFrame",
        "foxglove.FrameTransforms", "foxglove.SceneUpdate", "slamnav.service_status_t",
        "slamnav.navigation_status_t", "slamnav.navigation_command_t"}) {
    const json schema = json::parse(schema_of(name));
    EXPECT_EQ(schema["type"], "object") << name;
    EXPECT_FALSE(schema["properties"].empty()) << name;
  }
  EXPECT_THROW(schema_of("foxglove.Nothing"), std::invalid_argument);
}

TEST(FoxgloveMessages, AGoCommandFromAClientBecomesANavigationCommand) {
  const auto go = navigation_command_from_json({{"command", 2}, {"x", 1.5}, {"y", -2.0}}, 77);
  EXPECT_EQ(go.command, +navigation_command_t::COMMAND_GO_TO);
  EXPECT_EQ(go.utime, 77);
  EXPECT_DOUBLE_EQ(go.x, 1.5);
  EXPECT_DOUBLE_EQ(go.y, -2.0);
  EXPECT_FALSE(go.use_theta);
  const auto explore = navigation_command_from_json({{"command", 1}, {"strategy", "gain"}}, 0);
  EXPECT_EQ(explore.command, +navigation_command_t::COMMAND_EXPLORE);
  EXPECT_EQ(explore.strategy, "gain");
  const auto follow = navigation_command_from_json(
      {{"command", 3}, {"waypoints_x", {1, 2}}, {"waypoints_y", {3, 4}}}, 0);
  EXPECT_EQ(follow.nwaypoints, 2);
}

TEST(FoxgloveMessages, ABadCommandIsRefusedNamingTheField) {
  const auto refused = [](const json& j, const std::string& words) {
    try {
      navigation_command_from_json(j, 0);
      ADD_FAILURE() << "accepted " << j.dump();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused(json::array(), "JSON object");
  refused({{"x", 1}}, "'command' is missing");
  refused({{"command", 9}}, "'command' must be");
  refused({{"command", 2}, {"x", 1}}, "'y' is missing");
  refused({{"command", 2}, {"x", 1}, {"y", "north"}}, "'y' must be a number");
  refused({{"command", 2}, {"x", 1}, {"y", std::numeric_limits<double>::infinity()}},
          "'y' is not finite");
  refused({{"command", 3}, {"waypoints_x", {1}}, {"waypoints_y", json::array()}},
          "differ in length");
  refused({{"command", 1}, {"use_theta", 1}}, "'use_theta'");
}

TEST(FoxgloveMessages, AClientMayPublishOnlyCommandsAndOnlyAsJson) {
  EXPECT_EQ(command_from_client("NAVIGATION_COMMAND", R"({"command": 0})", 5).utime, 5);
  EXPECT_THROW(command_from_client("VELOCITY_COMMAND", R"({"command": 0})", 5),
               std::invalid_argument);
  EXPECT_THROW(command_from_client("NAVIGATION_COMMAND", "{command: 0", 5), std::invalid_argument);
}

}  // namespace
}  // namespace slamnav::bridge
