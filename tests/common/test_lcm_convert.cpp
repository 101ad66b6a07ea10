// The conversions between the algorithms' structs and the LCM messages.
#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/common/lcm_convert.hpp"

using namespace slamnav;

TEST(LcmConvert, APoseEstimateSurvivesEncodingWithItsCovarianceInRowMajorOrder) {
  PoseEstimate e;
  e.utime = 1'234'567;
  e.pose = {1.5, -2.0, 0.25};
  e.covariance << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  e.source = "icp";
  e.status = pose_estimate_t::STATUS_DEGRADED;
  e.match_quality = 0.5f;
  const pose_estimate_t msg = to_message(e);
  EXPECT_EQ(msg.covariance[1], 2.0);  // (0, 1)
  EXPECT_EQ(msg.covariance[3], 4.0);  // (1, 0)
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  pose_estimate_t decoded;
  ASSERT_TRUE(decode_exact(bytes.data(), static_cast<uint32_t>(bytes.size()), decoded));
  const PoseEstimate back = from_message(decoded);
  EXPECT_EQ(back.utime, e.utime);
  EXPECT_EQ(back.pose.x, 1.5);
  EXPECT_EQ(back.pose.y, -2.0);
  EXPECT_EQ(back.pose.theta, 0.25);
  EXPECT_EQ(back.covariance, e.covariance);
  EXPECT_EQ(back.source, "icp");
  EXPECT_EQ(back.status, int8_t{pose_estimate_t::STATUS_DEGRADED});
  EXPECT_EQ(back.match_quality, 0.5f);
}

TEST(LcmConvert, APoseEstimatesHeadingIsWrapped) {
  PoseEstimate e;
  e.pose = {0.0, 0.0, 2.0 * M_PI + 0.5};
  EXPECT_NEAR(to_message(e).theta, 0.5, 1e-12);
  e.pose.theta = -M_PI - 0.5;
  EXPECT_NEAR(to_message(e).theta, M_PI - 0.5, 1e-12);
}

TEST(LcmConvert, PathPointsAndWaypointsRoundTrip) {
  const std::vector<Eigen::Vector2d> points = {{0, 0}, {1, 0.5}, {2, -1}};
  path_t path{};
  set_points(path, points);
  EXPECT_EQ(path.npoints, 3);
  EXPECT_EQ(points_of(path), points);
  navigation_command_t command{};
  set_waypoints(command, points);
  EXPECT_EQ(command.nwaypoints, 3);
  EXPECT_EQ(waypoints_of(command), points);
  set_points(path, {});
  EXPECT_EQ(path.npoints, 0);
  EXPECT_TRUE(points_of(path).empty());
}

TEST(LcmConvert, ACountThatDisagreesWithTheArraysIsRefusedNamingTheType) {
  path_t path{};
  set_points(path, {{0, 0}, {1, 1}});
  path.npoints = 3;
  try {
    points_of(path);
    FAIL() << "a count of 3 over 2 points was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("path_t"), std::string::npos) << e.what();
  }
  navigation_command_t command{};
  set_waypoints(command, {{0, 0}});
  command.waypoints_y.clear();
  EXPECT_THROW(waypoints_of(command), std::invalid_argument);
  command.nwaypoints = -1;
  EXPECT_THROW(waypoints_of(command), std::invalid_argument);
}

TEST(LcmConvert, ADepthImageSurvivesEncodingWithItsIntrinsicsAndMount) {
  DepthImage d;
  d.utime = 7'000'000;
  d.camera = "sim_depth";
  d.width = 3;
  d.height = 2;
  d.fx = 60.0;
  d.fy = 61.0;
  d.cx = 1.5;
  d.cy = 1.0;
  d.mount_x = 0.1;
  d.mount_y = -0.02;
  d.mount_z = 0.45;
  d.mount_yaw = 0.05;
  d.mount_pitch = 0.35;
  d.depth_mm = {0, 1, 2000, 32767, 450, 0};
  const depth_image_t msg = to_message(d);
  EXPECT_EQ(msg.size, 6);
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  depth_image_t decoded;
  ASSERT_TRUE(decode_exact(bytes.data(), static_cast<uint32_t>(bytes.size()), decoded));
  const DepthImage back = from_message(decoded);
  EXPECT_EQ(back.utime, d.utime);
  EXPECT_EQ(back.camera, d.camera);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.fx, 60.0);
  EXPECT_EQ(back.fy, 61.0);
  EXPECT_EQ(back.cx, 1.5);
  EXPECT_EQ(back.cy, 1.0);
  EXPECT_EQ(back.mount_x, 0.1);
  EXPECT_EQ(back.mount_y, -0.02);
  EXPECT_EQ(back.mount_z, 0.45);
  EXPECT_EQ(back.mount_yaw, 0.05);
  EXPECT_EQ(back.mount_pitch, 0.35);
  EXPECT_EQ(back.depth_mm, d.depth_mm);
  EXPECT_EQ(back.at(2, 0), 2000);
  EXPECT_EQ(back.at(0, 1), 32767);
}
