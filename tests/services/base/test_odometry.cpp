#include <gtest/gtest.h>

#include <cmath>

#include "base/odometry.hpp"

using slamnav::base::WheelJumpFilter;

using slamnav::base::DiffDriveOdometry;

namespace {
// Feeds constant wheel speeds for `seconds` at 50 Hz.
void drive(DiffDriveOdometry& odo, double left_mps, double right_mps, double seconds, double& left,
           double& right, int64_t& utime) {
  for (long i = 0; i < std::lround(seconds * 50); ++i) {
    left += left_mps / 50.0;
    right += right_mps / 50.0;
    utime += 20000;
    odo.update(left, right, left_mps, right_mps, utime);
  }
}
}  // namespace

TEST(DiffDriveOdometry, StraightLine) {
  DiffDriveOdometry odo(0.5);
  double l = 3.0, r = -2.0;  // arbitrary encoder origins
  int64_t t = 0;
  odo.update(l, r, 0, 0, t);
  drive(odo, 0.2, 0.2, 5.0, l, r, t);
  EXPECT_NEAR(odo.state().pose.x, 1.0, 1e-9);
  EXPECT_NEAR(odo.state().pose.y, 0.0, 1e-9);
  EXPECT_NEAR(odo.state().left_distance, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(odo.state().v, 0.2);
}

TEST(DiffDriveOdometry, ConstantWheelSpeedsDriveACircle) {
  // Radius R = b/2 (vr + vl) / (vr - vl); here b = 0.5, vl = 0.1, vr = 0.2 -> R = 0.75 m.
  DiffDriveOdometry odo(0.5);
  double l = 0, r = 0;
  int64_t t = 0;
  odo.update(l, r, 0, 0, t);
  const double omega = (0.2 - 0.1) / 0.5;
  drive(odo, 0.1, 0.2, 7.84, l, r, t);  // 392 steps of 20 ms: about a quarter circle
  // Counter-clockwise from the origin heading +x around the centre (0, 0.75).
  const double theta = 392 * 0.02 * omega;
  EXPECT_NEAR(odo.state().pose.x, 0.75 * std::sin(theta), 1e-6);
  EXPECT_NEAR(odo.state().pose.y, 0.75 * (1 - std::cos(theta)), 1e-6);
  EXPECT_NEAR(odo.state().pose.theta, theta, 1e-9);
  EXPECT_NEAR(odo.state().omega, omega, 1e-12);
}

TEST(DiffDriveOdometry, SpinInPlaceKeepsPosition) {
  DiffDriveOdometry odo(0.52);
  double l = 0, r = 0;
  int64_t t = 0;
  odo.update(l, r, 0, 0, t);
  drive(odo, -0.1, 0.1, 2 * M_PI * 0.26 / 0.1, l, r, t);  // one full turn
  EXPECT_NEAR(odo.state().pose.x, 0.0, 1e-9);
  EXPECT_NEAR(odo.state().pose.y, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(odo.state().pose.theta), 0.0, 0.02);
}

TEST(DiffDriveOdometry, ContinueFromKeepsThePoseAcrossAnEncoderRestart) {
  DiffDriveOdometry odo(0.5);
  double l = 0, r = 0;
  int64_t t = 0;
  odo.update(l, r, 0, 0, t);
  drive(odo, 0.2, 0.2, 1.0, l, r, t);
  const double x = odo.state().pose.x;
  odo.continue_from(0.0, 0.0);  // the ODrive rebooted: counts start again at zero
  odo.update(0.1, 0.1, 0.2, 0.2, t + 20000);
  EXPECT_NEAR(odo.state().pose.x, x + 0.1, 1e-9);
}

TEST(WheelJumpFilter, RejectsASwappedReplyAndTakesTheNextTrueOne) {
  using V = WheelJumpFilter::Verdict;
  WheelJumpFilter filter(5.0);
  // 50 Hz readings of a robot 40 m down the road: left +40 m, right +40 m.
  EXPECT_EQ(filter.check(40.0, 40.0, 0), V::kTaken);
  EXPECT_EQ(filter.check(40.004, 40.004, 20'000), V::kTaken);
  // "f 1" answered with axis 0's counts: the right wheel reads -40 m (mirrored mounting).
  EXPECT_EQ(filter.check(40.008, -40.008, 40'000), V::kRejected);
  EXPECT_EQ(filter.check(40.012, 40.012, 60'000), V::kTaken);
  EXPECT_EQ(filter.rejected(), 1u);
}

TEST(WheelJumpFilter, AJumpThatStaysIsAnEncoderRestart) {
  using V = WheelJumpFilter::Verdict;
  WheelJumpFilter filter(5.0, 3);
  EXPECT_EQ(filter.check(12.0, 12.0, 0), V::kTaken);
  EXPECT_EQ(filter.check(0.0, 0.0, 20'000), V::kRejected);
  EXPECT_EQ(filter.check(0.001, 0.001, 40'000), V::kRejected);
  EXPECT_EQ(filter.check(0.002, 0.002, 60'000), V::kRestarted);
  EXPECT_EQ(filter.check(0.003, 0.003, 80'000), V::kTaken);  // from the new counts on
}

TEST(WheelJumpFilter, FastButPossibleMotionAndLongGapsAreTaken) {
  using V = WheelJumpFilter::Verdict;
  WheelJumpFilter filter(5.0);
  EXPECT_EQ(filter.check(0.0, 0.0, 0), V::kTaken);
  EXPECT_EQ(filter.check(0.09, -0.09, 20'000), V::kTaken);  // 4.5 m/s each way: a hard spin
  EXPECT_EQ(filter.check(3.0, 3.0, 1'020'000), V::kTaken);  // a second without readings
  filter.reset();
  EXPECT_EQ(filter.check(100.0, 100.0, 1'040'000), V::kTaken);  // after a reconnect: anything
  EXPECT_EQ(filter.rejected(), 0u);
}
