#include <gtest/gtest.h>

#include <random>

#include "sim/sim_pace.hpp"

using namespace slamnav::sim;

namespace {

PaceConfig at_ten_x(int64_t max_lead_us = 0) {
  PaceConfig c;
  c.speed = 10.0;
  c.max_step_us = 50'000;
  c.max_lead_us = max_lead_us;
  c.max_hold_wall_us = 2'000'000;
  return c;
}

}  // namespace

TEST(SimPace, FollowsTheWallClockTimesTheSpeedInSmallSteps) {
  SimPace pace(at_ten_x());
  int64_t sim = 0;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int64_t> step(100, 4'000);  // wall us between calls
  int64_t wall = 1'000'000;
  sim = pace.target(wall, sim);
  const int64_t wall0 = wall;
  for (int i = 0; i < 5000; ++i) {
    wall += step(rng);
    sim = pace.target(wall, sim);
  }
  EXPECT_NEAR(static_cast<double>(sim), 10.0 * static_cast<double>(wall - wall0), 1.0);
  EXPECT_EQ(pace.dropped_sim_us(), 0);
}

TEST(SimPace, AStalledSimulatorDoesNotCatchUpInOneBurst) {
  SimPace pace(at_ten_x());
  int64_t sim = pace.target(0, 0);
  sim = pace.target(1'000, sim);
  EXPECT_EQ(sim, 10'000);
  sim = pace.target(201'000, sim);  // not scheduled for 0.2 s of wall time: 2 s simulated
  EXPECT_EQ(sim, 60'000);
  EXPECT_EQ(pace.dropped_sim_us(), 2'000'000 - 50'000);
  sim = pace.target(202'000, sim);  // and afterwards it runs at the speed again
  EXPECT_EQ(sim, 70'000);
}

TEST(SimPace, WaitsForAStackThatFallsBehindAndDoesNotMakeTheTimeUp) {
  SimPace pace(at_ten_x(500'000));
  int64_t sim = pace.target(0, 0);
  pace.on_stack_time(0, 0);
  int64_t wall = 0;
  for (int i = 0; i < 200; ++i) sim = pace.target(wall += 1'000, sim);  // 0.2 s wall: 2 s wanted
  EXPECT_EQ(sim, 500'000);                                              // held at the lead
  EXPECT_TRUE(pace.holding());
  EXPECT_GT(pace.held_wall_us(), 100'000);
  pace.on_stack_time(400'000, wall);  // the stack caught up to 0.4 s
  sim = pace.target(wall += 1'000, sim);
  EXPECT_EQ(sim, 510'000);  // one step on, not the 1.5 s waited
  EXPECT_FALSE(pace.holding());
  for (int i = 0; i < 100; ++i) sim = pace.target(wall += 1'000, sim);
  EXPECT_EQ(sim, 900'000);
  EXPECT_EQ(pace.silences(), 0);
}

TEST(SimPace, ASilentStackIsNotWaitedForever) {
  SimPace pace(at_ten_x(500'000));
  int64_t sim = pace.target(0, 0);
  pace.on_stack_time(0, 0);
  int64_t wall = 0;
  while (wall < 3'000'000) sim = pace.target(wall += 1'000, sim);
  // Held until 2 s of wall time without a pose, then free at 10x.
  EXPECT_NEAR(static_cast<double>(sim), 500'000 + 10.0 * 1'000'000, 20'000);
  EXPECT_EQ(pace.silences(), 1);
  pace.on_stack_time(sim - 100'000, wall);  // back: lockstep again
  const int64_t resumed = sim;
  for (int i = 0; i < 100; ++i) sim = pace.target(wall += 1'000, sim);
  EXPECT_EQ(sim, resumed + 400'000);
}

TEST(SimPace, BeforeTheStackSpeaksTheClockRunsFree) {
  SimPace pace(at_ten_x(500'000));
  int64_t sim = pace.target(0, 0);
  for (int i = 0; i < 100; ++i) sim = pace.target((i + 1) * 1'000, sim);
  EXPECT_EQ(sim, 1'000'000);
}

TEST(SimPace, RejectsASpeedOfZero) {
  PaceConfig c = at_ten_x();
  c.speed = 0.0;
  EXPECT_THROW(SimPace{c}, std::invalid_argument);
}

TEST(SimPace, SlowsDownWhileTheMachineIsSlowToScheduleItAndRecovers) {
  PaceConfig c = at_ten_x();
  c.max_lag_us = 30'000;  // 30 ms simulated: a 3 ms wait at 10x
  c.lag_memory_us = 1'000'000;
  SimPace pace(c);
  int64_t wall = 0, sim = pace.target(0, 0);
  for (int i = 0; i < 1000; ++i) sim = pace.target(wall += 1'000, sim);  // prompt: 1 ms turns
  EXPECT_DOUBLE_EQ(pace.speed_now(), 10.0);
  for (int i = 0; i < 100; ++i) sim = pace.target(wall += 10'000, sim);  // busy: 10 ms turns
  EXPECT_NEAR(pace.speed_now(), 3.0, 1e-9);
  const int64_t before = sim;
  for (int i = 0; i < 100; ++i) sim = pace.target(wall += 10'000, sim);
  EXPECT_NEAR(static_cast<double>(sim - before), 3.0 * 1'000'000, 1.0);
  for (int i = 0; i < 3000; ++i) sim = pace.target(wall += 1'000, sim);  // prompt again
  EXPECT_DOUBLE_EQ(pace.speed_now(), 10.0);
}
