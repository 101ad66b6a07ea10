#include <gtest/gtest.h>

#include <cmath>

#include "lidar/scan_assembler.hpp"

using namespace slamnav::rplidar;

namespace {
std::vector<Measurement> revolution(int n, float distance_mm) {
  std::vector<Measurement> out;
  for (int i = 0; i < n; ++i) {
    Measurement m;
    m.angle_deg = 360.0f * i / n;
    m.distance_mm = distance_mm;
    m.quality = 100;
    m.start = i == 0;
    out.push_back(m);
  }
  return out;
}
}  // namespace

TEST(ScanAssembler, OneScanPerRevolutionAfterTheFirstStart) {
  ScanAssembler assembler(AssemblerConfig{});
  std::vector<slamnav::LaserScan> done;
  auto partial = revolution(100, 1000);
  partial.erase(partial.begin(), partial.begin() + 50);  // joined mid-turn: no start flag
  assembler.add(partial, 0, done);
  assembler.add(revolution(100, 1000), 100000, done);
  EXPECT_TRUE(done.empty());
  assembler.add(revolution(100, 2000), 200000, done);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].utime, 100000);
  EXPECT_EQ(done[0].size(), 100u);
  EXPECT_NEAR(done[0].scan_duration, 0.1f, 1e-6f);
  EXPECT_FLOAT_EQ(done[0].ranges[0], 1.0f);
}

// A reader that was late (the host busy) gets two revolutions and the start of a third in one
// read: each keeps its own time, back-dated from the read at the sample period.
TEST(ScanAssembler, RevolutionsReadTogetherKeepTheirOwnTimes) {
  AssemblerConfig config;
  config.us_per_sample = 1000.0;  // 100 samples: 0.1 s a revolution
  const auto late_read = [] {
    std::vector<Measurement> m = revolution(100, 2000);
    const auto third = revolution(100, 3000);
    m.insert(m.end(), third.begin(), third.end());
    m.push_back(revolution(100, 4000).front());
    return m;  // 201 samples
  }();
  ScanAssembler assembler(config);
  std::vector<slamnav::LaserScan> done;
  assembler.add(revolution(100, 1000), 100'000, done);  // read as its last sample came
  assembler.add(late_read, 301'000, done);              // 0.2 s late
  ASSERT_EQ(done.size(), 3u);
  EXPECT_EQ(done[0].utime, 1'000);
  EXPECT_EQ(done[1].utime, 101'000);
  EXPECT_EQ(done[2].utime, 201'000);
  for (const auto& scan : done) EXPECT_NEAR(scan.scan_duration, 0.1f, 1e-6f);
  // Without the period (a device that did not say) both late ones get the read's time.
  ScanAssembler flat(AssemblerConfig{});
  std::vector<slamnav::LaserScan> flat_done;
  flat.add(revolution(100, 1000), 100'000, flat_done);
  flat.add(late_read, 301'000, flat_done);
  ASSERT_EQ(flat_done.size(), 3u);
  EXPECT_EQ(flat_done[1].utime, 301'000);
  EXPECT_EQ(flat_done[2].utime, 301'000);
}

TEST(ScanAssembler, DropsInvalidReturnsAndDecimates) {
  AssemblerConfig config;
  config.decimation = 4;
  config.range_max = 5.0f;
  ScanAssembler assembler(config);
  auto rev = revolution(400, 1000);
  for (int i = 0; i < 400; i += 2) rev[i].distance_mm = 0;  // half have no return
  rev[1].distance_mm = 6000;                                // beyond range_max
  rev[3].distance_mm = 100;                                 // inside range_min
  std::vector<slamnav::LaserScan> done;
  assembler.add(rev, 0, done);
  assembler.add(revolution(400, 1000), 1, done);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].size(), 198u / 4u + 1u);  // 198 valid samples, every 4th kept
  for (float r : done[0].ranges) EXPECT_FLOAT_EQ(r, 1.0f);
  EXPECT_EQ(assembler.stats().invalid, 202u);
}

TEST(ScanAssembler, AnglesBecomeCounterClockwiseRadians) {
  EXPECT_NEAR(wire_angle_to_ccw_rad(0.0f), 0.0f, 1e-6f);
  EXPECT_NEAR(wire_angle_to_ccw_rad(90.0f), -M_PI / 2, 1e-6f);  // clockwise 90 = right
  EXPECT_NEAR(wire_angle_to_ccw_rad(270.0f), M_PI / 2, 1e-6f);  // = left
  EXPECT_NEAR(std::abs(wire_angle_to_ccw_rad(180.0f)), M_PI, 1e-6f);
}

TEST(ScanAssembler, SparseRevolutionsAreNotPublished) {
  AssemblerConfig config;
  config.min_samples = 50;
  ScanAssembler assembler(config);
  std::vector<slamnav::LaserScan> done;
  assembler.add(revolution(10, 1000), 0, done);
  assembler.add(revolution(10, 1000), 1, done);
  EXPECT_TRUE(done.empty());
  EXPECT_EQ(assembler.stats().too_sparse, 1u);
}
