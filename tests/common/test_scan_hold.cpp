// ScanHold: a scan is handed on once the odometry of its time has come, whatever the delay of
// the odometry's relay; before any odometry and when the odometry stalls it is not held up.
#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "slamnav/common/scan_hold.hpp"

namespace {

using slamnav::LaserScan;
using slamnav::ScanHold;

LaserScan scan_at(int64_t utime) {
  LaserScan s;
  s.utime = utime;
  return s;
}

TEST(ScanHold, BeforeAnyOdometryAScanGoesStraightOn) {
  ScanHold hold;
  const auto ready = hold.on_scan(scan_at(100));
  ASSERT_EQ(ready.size(), 1u);
  EXPECT_EQ(ready[0].utime, 100);
}

TEST(ScanHold, AScanWaitsForOdometryAtOrAfterItsTime) {
  ScanHold hold;
  EXPECT_FALSE(hold.on_odometry(90));
  EXPECT_TRUE(hold.on_scan(scan_at(100)).empty());
  EXPECT_FALSE(hold.on_odometry(95)) << "still before the scan";
  const auto released = hold.on_odometry(110);
  ASSERT_TRUE(released);
  EXPECT_EQ(released->utime, 100);
  EXPECT_FALSE(hold.flush());
  const auto covered = hold.on_scan(scan_at(105));
  ASSERT_EQ(covered.size(), 1u) << "odometry at 110 covers a scan at 105";
}

TEST(ScanHold, WhenTheOdometryStallsTheNextScanHandsOnTheHeldOneFirst) {
  ScanHold hold;
  hold.on_odometry(90);
  EXPECT_TRUE(hold.on_scan(scan_at(100)).empty());
  const auto ready = hold.on_scan(scan_at(200));
  ASSERT_EQ(ready.size(), 1u);
  EXPECT_EQ(ready[0].utime, 100);
  const auto last = hold.flush();
  ASSERT_TRUE(last);
  EXPECT_EQ(last->utime, 200);
}

// Odometry at 50 Hz and scans at 10 Hz, in time order, the odometry relayed with a random
// delay of up to 80 ms (less than a scan's period): once odometry has come at all, each scan is
// handed on with every odometry reading up to its time already taken; none is lost, and they
// keep their order.
TEST(ScanHold, WhateverTheRelaysDelayEachScanHasAllTheOdometryUpToItsTime) {
  for (int seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(static_cast<uint32_t>(seed));
    std::uniform_int_distribution<int64_t> delay(0, 80'000);
    struct Arrival {
      int64_t at;
      bool odometry;
      int64_t utime;
    };
    std::vector<Arrival> arrivals;
    for (int64_t t = 0; t <= 5'000'000; t += 20'000) arrivals.push_back({t + delay(rng), true, t});
    for (int64_t t = 5'000; t <= 5'000'000; t += 100'000) arrivals.push_back({t, false, t});
    std::stable_sort(arrivals.begin(), arrivals.end(),
                     [](const Arrival& a, const Arrival& b) { return a.at < b.at; });
    // A relay keeps its own order: the odometry's stamps arrive increasing.
    std::vector<int64_t> odometry_order;
    for (const auto& a : arrivals)
      if (a.odometry) odometry_order.push_back(a.utime);
    size_t next = 0;
    for (auto& a : arrivals)
      if (a.odometry) a.utime = odometry_order[next++];
    std::sort(odometry_order.begin(), odometry_order.end());
    ScanHold hold;
    int64_t latest = -1;
    std::vector<int64_t> handed;
    const auto check = [&](const LaserScan& s) {
      if (latest >= 0) {
        EXPECT_GE(latest, s.utime) << "seed " << seed << ": the scan at " << s.utime;
      }
      handed.push_back(s.utime);
    };
    for (const auto& a : arrivals) {
      if (a.odometry) {
        latest = std::max(latest, a.utime);
        if (const auto s = hold.on_odometry(a.utime)) check(*s);
      } else {
        for (const auto& s : hold.on_scan(scan_at(a.utime))) check(s);
      }
    }
    if (const auto s = hold.flush()) handed.push_back(s->utime);
    ASSERT_EQ(handed.size(), 50u) << "seed " << seed;
    EXPECT_TRUE(std::is_sorted(handed.begin(), handed.end()));
  }
}

}  // namespace
