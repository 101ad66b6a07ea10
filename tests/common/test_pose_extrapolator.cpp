#include <gtest/gtest.h>

#include <cmath>

#include "slamnav/common/pose_extrapolator.hpp"

using slamnav::Pose2;
using slamnav::PoseExtrapolator;

namespace {

constexpr int64_t kTick = 20'000;  // 50 Hz odometry

void expect_pose_near(const Pose2& a, const Pose2& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(slamnav::wrap_angle(a.theta - b.theta), 0.0, tol);
}

// The robot drives an arc: 0.2 m/s, 0.5 rad/s. Odometry starts at its own origin; the map pose
// is the odometry pose moved by `map_from_odom`.
Pose2 odometry_at(int64_t utime) {
  const double t = static_cast<double>(utime) * 1e-6, v = 0.2, w = 0.5;
  return {v / w * std::sin(w * t), v / w * (1.0 - std::cos(w * t)), w * t};
}

const Pose2 kMapFromOdom(3.0, -1.0, 0.7);

}  // namespace

TEST(PoseExtrapolator, NothingBeforeAnEstimateAndOdometry) {
  PoseExtrapolator e;
  EXPECT_FALSE(e.now());
  e.add_odometry(0, odometry_at(0));
  EXPECT_FALSE(e.now());
}

TEST(PoseExtrapolator, ALateEstimateIsMovedOnByTheOdometrySinceItsTime) {
  PoseExtrapolator e;
  for (int64_t t = 0; t <= 50 * kTick; t += kTick) e.add_odometry(t, odometry_at(t));
  // The estimate of the pose 0.6 s ago arrives now (between two readings: interpolated).
  const int64_t late = 50 * kTick - 30 * kTick - kTick / 2;
  e.add_estimate(late, kMapFromOdom * odometry_at(late));
  ASSERT_TRUE(e.now());
  // Interpolating between readings is linear, the arc is not: within a millimetre.
  expect_pose_near(*e.now(), kMapFromOdom * odometry_at(50 * kTick), 1e-3);
  EXPECT_EQ(*e.newest_odometry_utime(), 50 * kTick);
  EXPECT_EQ(*e.estimate_utime(), late);
  // Further odometry keeps moving the pose on without a new estimate.
  e.add_odometry(51 * kTick, odometry_at(51 * kTick));
  expect_pose_near(*e.now(), kMapFromOdom * odometry_at(51 * kTick), 1e-3);
}

TEST(PoseExtrapolator, AnEstimateCorrectsTheOdometryDrift) {
  PoseExtrapolator e;
  e.add_odometry(0, odometry_at(0));
  e.add_estimate(0, kMapFromOdom * odometry_at(0));
  e.add_odometry(kTick, odometry_at(kTick));
  // The estimator found the robot 5 cm further left than the odometry says.
  const Pose2 corrected = kMapFromOdom * odometry_at(kTick) * Pose2(0.0, 0.05, 0.0);
  e.add_estimate(kTick, corrected);
  expect_pose_near(*e.now(), corrected, 1e-9);
}

TEST(PoseExtrapolator, AnEstimateBeforeAnyOdometryIsAnchoredAtTheFirstReading) {
  PoseExtrapolator e;
  e.add_estimate(0, Pose2(1.0, 2.0, 0.3));
  EXPECT_FALSE(e.now());
  e.add_odometry(kTick, Pose2(5.0, 5.0, 1.0));
  expect_pose_near(*e.now(), Pose2(1.0, 2.0, 0.3), 1e-9);
}

TEST(PoseExtrapolator, OdometryRestartingDropsTheAnchorUntilTheNextEstimate) {
  PoseExtrapolator e;
  e.add_odometry(10 * kTick, odometry_at(10 * kTick));
  e.add_estimate(10 * kTick, kMapFromOdom * odometry_at(10 * kTick));
  ASSERT_TRUE(e.now());
  e.add_odometry(0, Pose2());  // the base restarted: a new odometry frame
  EXPECT_FALSE(e.now());
  e.add_estimate(0, Pose2(4.0, 4.0, 0.0));
  expect_pose_near(*e.now(), Pose2(4.0, 4.0, 0.0), 1e-9);
}
