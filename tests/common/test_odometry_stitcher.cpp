// A restarted base driver's odometry (back at zero after a silence) is continued from where the
// last driver's stopped; motion back to the start, and a log replayed again, are not restarts.
#include <gtest/gtest.h>

#include "slamnav/common/odometry_stitcher.hpp"

using slamnav::OdometryStitcher;
using slamnav::Pose2;
using slamnav::WheelOdometry;

namespace {

WheelOdometry reading(int64_t utime, const Pose2& pose, double left, double right) {
  WheelOdometry o;
  o.utime = utime;
  o.pose = pose;
  o.left_distance = left;
  o.right_distance = right;
  return o;
}

void expect_pose_near(const Pose2& a, const Pose2& b) {
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
  EXPECT_NEAR(slamnav::wrap_angle(a.theta - b.theta), 0.0, 1e-9);
}

}  // namespace

TEST(OdometryStitcher, ARestartAtZeroAfterASilenceContinuesWhereTheLastDriverStopped) {
  OdometryStitcher s;
  const Pose2 stopped(2.0, 1.0, 0.5);
  s.continued(reading(0, Pose2(), 0.0, 0.0));
  s.continued(reading(10'000'000, stopped, 2.3, 2.1));
  // Started again 1.5 s later: at zero, then 0.1 m ahead.
  const auto first = s.continued(reading(11'500'000, Pose2(), 0.0, 0.0));
  expect_pose_near(first.pose, stopped);
  EXPECT_NEAR(first.left_distance, 2.3, 1e-12);
  const auto ahead = s.continued(reading(11'600'000, Pose2(0.1, 0.0, 0.0), 0.1, 0.1));
  expect_pose_near(ahead.pose, stopped * Pose2(0.1, 0.0, 0.0));
  EXPECT_NEAR(ahead.right_distance, 2.2, 1e-12);
  EXPECT_EQ(s.restarts(), 1);
  // What relates the continued frame to the driver's: a map saved against one is saved
  // against the other with it.
  expect_pose_near(s.odometry_from_driver() * Pose2(0.1, 0.0, 0.0), ahead.pose);
}

TEST(OdometryStitcher, DrivingBackToTheStartOrAShortGapIsNoRestart) {
  OdometryStitcher s;
  s.continued(reading(0, Pose2(), 0.0, 0.0));
  s.continued(reading(1'000'000, Pose2(0.2, 0.0, 0.0), 0.2, 0.2));
  // Back at the origin 20 ms later, wheels at zero: motion, not a restart.
  expect_pose_near(s.continued(reading(1'020'000, Pose2(), 0.0, 0.0)).pose, Pose2());
  // Wheels not at zero after a silence: the same driver, its feedback stalled.
  s.continued(reading(2'000'000, Pose2(0.5, 0.0, 0.0), 0.5, 0.5));
  expect_pose_near(s.continued(reading(3'000'000, Pose2(0.5, 0.01, 0.0), 0.5, 0.52)).pose,
                   Pose2(0.5, 0.01, 0.0));
  EXPECT_EQ(s.restarts(), 0);
}

TEST(OdometryStitcher, ALogReplayedAgainStartsOver) {
  OdometryStitcher s;
  s.continued(reading(0, Pose2(), 0.0, 0.0));
  s.continued(reading(5'000'000, Pose2(1.0, 0.0, 0.0), 1.0, 1.0));
  s.continued(reading(6'000'000, Pose2(), 0.0, 0.0));  // a restart: continued at (1, 0)
  ASSERT_EQ(s.restarts(), 1);
  // The log again from its start: its own frame, as its consumers start over.
  expect_pose_near(s.continued(reading(0, Pose2(0.3, 0.0, 0.0), 0.3, 0.3)).pose,
                   Pose2(0.3, 0.0, 0.0));
}
