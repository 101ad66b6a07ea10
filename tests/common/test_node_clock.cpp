#include <gtest/gtest.h>

#include "slamnav/common/node_clock.hpp"
#include "slamnav/common/process_stats.hpp"

TEST(NodeClock, FollowsWallClockWithoutSimulator) {
  slamnav::NodeClock clock;
  const int64_t before = slamnav::wall_utime();
  const int64_t now = clock.now_utime();
  EXPECT_GE(now, before);
  EXPECT_LE(now, slamnav::wall_utime());
  EXPECT_FALSE(clock.simulated());
  EXPECT_EQ(clock.wall_us_until(now - 5), 0);
}

TEST(NodeClock, FollowsSimClockAndNeverRunsFarAhead) {
  slamnav::NodeClock clock;
  clock.on_sim_clock(5'000'000, 10.0);
  EXPECT_TRUE(clock.simulated());
  EXPECT_DOUBLE_EQ(clock.speed(), 10.0);
  const int64_t now = clock.now_utime();
  EXPECT_GE(now, 5'000'000);
  EXPECT_LE(now, 5'000'000 + slamnav::NodeClock::kMaxExtrapolationUs);
  // At 10x, one simulated second is a tenth of a wall second away.
  const int64_t wait = clock.wall_us_until(now + 1'000'000);
  EXPECT_GT(wait, 80'000);
  EXPECT_LE(wait, 100'000);
}

TEST(NodeClock, NeverGoesBackwards) {
  slamnav::NodeClock clock;
  clock.on_sim_clock(2'000'000, 1.0);
  const int64_t first = clock.now_utime();
  clock.on_sim_clock(1'000'000, 1.0);  // a reordered tick
  EXPECT_GE(clock.now_utime(), first);
}

TEST(NodeClock, APausedSimulationStopsTheClockAtItsTick) {
  slamnav::NodeClock clock;
  clock.on_sim_clock(5'000'000, 0.0);
  const int64_t later = slamnav::monotonic_us() + 2'000;
  while (slamnav::monotonic_us() < later) {
  }
  EXPECT_EQ(clock.now_utime(), 5'000'000);
  EXPECT_EQ(clock.wall_us_until(5'500'000), slamnav::NodeClock::kPausedWaitUs);
  clock.on_sim_clock(5'010'000, 10.0);  // running again
  EXPECT_GE(clock.now_utime(), 5'010'000);
}
