#include <gtest/gtest.h>

#include <cmath>

#include "base/motion_limiter.hpp"

using namespace slamnav::base;

TEST(MotionLimiter, ClampsWhateverTheSenderAsks) {
  MotionLimiter limiter(MotionLimits{});
  limiter.command(5.0, 10.0, 0);
  MotionOutput out;
  for (int64_t t = 20000; t <= 2'000'000; t += 20000) {
    limiter.command(5.0, 10.0, t);
    out = limiter.step(t);
    ASSERT_LE(std::abs(out.v), 0.2 + 1e-12);
    ASSERT_LE(std::abs(out.omega), 1.0 + 1e-12);
  }
  EXPECT_DOUBLE_EQ(out.v, 0.2);
  EXPECT_DOUBLE_EQ(out.omega, 1.0);
}

TEST(MotionLimiter, RampsAtTheAccelerationLimit) {
  MotionLimits limits;
  limits.max_accel = 0.5;
  MotionLimiter limiter(limits);
  limiter.step(0);
  limiter.command(0.2, 0.0, 0);
  EXPECT_NEAR(limiter.step(100000).v, 0.05, 1e-12);  // 0.1 s at 0.5 m/s^2
  limiter.command(0.2, 0.0, 100000);
  EXPECT_NEAR(limiter.step(200000).v, 0.10, 1e-12);
}

TEST(MotionLimiter, WatchdogStopsAfterTheCommandTimeout) {
  MotionLimits limits;
  limits.command_timeout = 0.25;
  MotionLimiter limiter(limits);
  limiter.command(0.1, 0.0, 1'000'000);
  EXPECT_TRUE(limiter.step(1'000'000).stop_reason.empty());
  EXPECT_TRUE(limiter.step(1'240'000).stop_reason.empty());
  const auto out = limiter.step(1'260'000);
  EXPECT_EQ(out.stop_reason, "command timeout");
  EXPECT_EQ(out.v, 0.0);
}

TEST(MotionLimiter, LostLocalisationAndNaNStop) {
  MotionLimiter limiter(MotionLimits{});
  limiter.command(0.1, 0.0, 0);
  limiter.set_lost(true);
  EXPECT_EQ(limiter.step(10000).stop_reason, "localisation lost");
  limiter.set_lost(false);
  limiter.command(std::nan(""), 0.3, 20000);
  limiter.step(20000);
  EXPECT_EQ(limiter.step(40000).v, 0.0);
}

TEST(WheelSpeeds, FromBodyVelocity) {
  const auto w = to_wheel_speeds(0.2, 1.0, 0.5);
  EXPECT_DOUBLE_EQ(w.left, -0.05);
  EXPECT_DOUBLE_EQ(w.right, 0.45);
}
