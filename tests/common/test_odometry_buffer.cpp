// The odometry buffer every mapper reads its priors from.
#include <gtest/gtest.h>

#include "slamnav/common/odometry_buffer.hpp"

namespace slamnav {
namespace {

TEST(OdometryBuffer, InterpolatesBetweenReadingsAndHoldsTheEndsOutside) {
  OdometryBuffer b;
  EXPECT_FALSE(b.at(0));
  b.push(1'000'000, Pose2(0.0, 0.0, 0.0));
  b.push(2'000'000, Pose2(1.0, 0.0, 0.2));
  EXPECT_NEAR(b.at(1'500'000)->x, 0.5, 1e-12);
  EXPECT_NEAR(b.at(1'500'000)->theta, 0.1, 1e-12);
  EXPECT_NEAR(b.at(0)->x, 0.0, 1e-12);
  EXPECT_NEAR(b.at(3'000'000)->x, 1.0, 1e-12);
}

// A log whose clock is broken stamps every reading with the same time (Örebro's scans all say
// 0): the reading that came last is the odometry now, not the first one ever.
TEST(OdometryBuffer, AReadingStampedAsTheNewestReplacesIt) {
  OdometryBuffer b;
  for (int i = 0; i < 1000; ++i) b.push(0, Pose2(0.1 * i, 0.0, 0.0));
  EXPECT_NEAR(b.at(0)->x, 99.9, 1e-9);
  EXPECT_NEAR(b.newest()->second.x, 99.9, 1e-9);
  b.push(1'000'000, Pose2(100.0, 0.0, 0.0));
  EXPECT_NEAR(b.at(500'000)->x, 99.95, 1e-9) << "one reading was kept at time 0";
}

TEST(OdometryBuffer, AnOlderReadingStartsOver) {
  OdometryBuffer b;
  b.push(2'000'000, Pose2(5.0, 0.0, 0.0));
  b.push(1'000'000, Pose2(1.0, 0.0, 0.0));
  EXPECT_NEAR(b.at(2'000'000)->x, 1.0, 1e-12);
}

}  // namespace
}  // namespace slamnav
