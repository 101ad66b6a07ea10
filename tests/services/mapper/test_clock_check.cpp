#include <gtest/gtest.h>

#include "mapper/clock_check.hpp"

using slamnav::mapper::ClockCheck;

TEST(ClockCheck, AClockThatGoesForwardIsNeverBroken) {
  ClockCheck clock;
  for (int i = 0; i < 1000; ++i) {
    EXPECT_FALSE(clock.on_scan(i * 100000)) << "scan " << i;
    EXPECT_FALSE(clock.broken());
  }
}

// Every stamp the same (a log printed with too few digits, or all zero): broken at the first
// step, and the verdict changes once.
TEST(ClockCheck, AClockThatStandsStillIsBrokenAtItsFirstStep) {
  ClockCheck clock;
  int changes = 0;
  for (int i = 0; i < 500; ++i) {
    changes += clock.on_scan(0) ? 1 : 0;
    EXPECT_EQ(clock.broken(), i >= 1) << "scan " << i;
  }
  EXPECT_EQ(changes, 1);
}

// A working clock's rare repeats and a jump back (intel: 4 repeats in 910 scans) are not a
// broken clock, even two in a row.
TEST(ClockCheck, RareRepeatsAndAJumpBackAreNotABrokenClock) {
  ClockCheck clock;
  int64_t t = 0;
  for (int i = 0; i < 910; ++i) {
    if (i % 200 != 100 && i % 200 != 101 && i != 500) t += 100000;
    if (i == 700) t -= 5'000'000;
    clock.on_scan(t);
    EXPECT_FALSE(clock.broken()) << "scan " << i;
  }
}

// Six significant digits: runs of equal stamps with a jump between them, then a clock that
// goes forward again: broken, then working once at most a tenth of the window stood still.
TEST(ClockCheck, ABrokenClockThatGoesForwardAgainIsTrustedAgain) {
  ClockCheck clock;
  for (int i = 0; i < 300; ++i) clock.on_scan((i / 50) * 10'000'000);
  ASSERT_TRUE(clock.broken());
  int64_t t = 3'000'000'000;
  int scans_until_trusted = 0;
  while (clock.broken() && scans_until_trusted < 1000) {
    clock.on_scan(t += 100000);
    ++scans_until_trusted;
  }
  EXPECT_FALSE(clock.broken());
  // The window must first hold nine forward steps for every step that stood still.
  EXPECT_GT(scans_until_trusted, ClockCheck::kWindow / 2);
  EXPECT_LE(scans_until_trusted, ClockCheck::kWindow);
}

// A repeat at the very first step is all a clock has said so far: judged broken, and trusted
// again within ten scans.
TEST(ClockCheck, ARepeatAtTheFirstStepIsDoubtedForAFewScansOnly) {
  ClockCheck clock;
  clock.on_scan(0);
  clock.on_scan(0);
  EXPECT_TRUE(clock.broken());
  int64_t t = 0;
  for (int i = 0; i < 9; ++i) clock.on_scan(t += 100000);
  EXPECT_FALSE(clock.broken());
}
