// The mapper as the service runs it: odometry priors, the match-quality gate, lost status.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "mapper/mapper.hpp"
#include "scan_fixtures.hpp"

namespace slamnav::mapper {
namespace {

LaserScan stamped(LaserScan scan, int64_t utime) {
  scan.utime = utime;
  return scan;
}

// A damaged message: the span before the scan's start runs off the clock (a fuzzer found the
// overflow). The points come undeskewed.
TEST(Mapper, AScanStampedAtTheClocksStartIsNotDeskewed) {
  LaserScan scan = testing::scan_of(testing::test_room(), Pose2(), 90);
  scan.scan_duration = 0.1f;
  OdometryBuffer odometry;
  odometry.push(0, Pose2());
  odometry.push(100'000, Pose2(0.1, 0.0, 0.2));
  const MapperConfig config;
  for (const int64_t utime : {std::numeric_limits<int64_t>::min(), int64_t{50'000}}) {
    scan.utime = utime;
    EXPECT_EQ(scan_points(scan, odometry, config).size(),
              scan_points(scan, Pose2(), config).size());
  }
}

TEST(Mapper, FiveBadMatchesInARowMeanLostAndAGoodOneRecovers) {
  MapperConfig c;
  Mapper mapper(c);
  const auto office = sim::office_world();
  const auto corridor = sim::corridor_world();
  int64_t t = 0;
  for (int i = 0; i < 3; ++i) {
    mapper.on_odometry(t, Pose2());
    EXPECT_EQ(
        mapper.on_scan(stamped(testing::scan_of(office, office.start, 650, 0.005, i), t)).status,
        TrackingStatus::kOk);
    t += 100000;
  }
  const size_t points = mapper.map().reference_size();
  for (int i = 1; i <= 5; ++i) {
    mapper.on_odometry(t, Pose2());
    const auto u =
        mapper.on_scan(stamped(testing::scan_of(corridor, corridor.start, 650, 0.005, i), t));
    EXPECT_EQ(u.status, i < 5 ? TrackingStatus::kDegraded : TrackingStatus::kLost)
        << "bad match " << i << ": quality " << u.fit.quality << " overlap " << u.fit.overlap;
    EXPECT_FALSE(u.map_updated);
    t += 100000;
  }
  EXPECT_EQ(mapper.map().reference_size(), points) << "poor matches add no points";
  mapper.on_odometry(t, Pose2());
  const auto back =
      mapper.on_scan(stamped(testing::scan_of(office, office.start, 650, 0.005, 7), t));
  EXPECT_EQ(back.status, TrackingStatus::kOk);
}

// The robot was carried aside (wheels slipping on a cable): odometry saw nothing.
ScanUpdate after_a_jump(bool recovery, const Pose2& moved) {
  MapperConfig c;
  c.lost_after = 1;  // try the wider search at the first poor match
  c.recovery.enabled = recovery;
  Mapper mapper(c);
  const auto office = sim::office_world();
  mapper.on_odometry(0, Pose2());
  mapper.on_scan(stamped(testing::scan_of(office, office.start), 0));
  mapper.on_odometry(100000, Pose2());
  return mapper.on_scan(
      stamped(testing::scan_of(office, office.start * moved, 650, 0.005, 3), 100000));
}

TEST(Mapper, TheWiderSearchRecoversFromJumpsTheIcpCannotBridge) {
  // Jumps in the map frame (where the robot started); ICP alone bridges some of them.
  const std::vector<Pose2> jumps = {
      {0.45, 0.2, 0.33}, {-0.4, 0.3, -0.33}, {0.2, -0.45, 0.3}, {0.45, 0.45, 0.0}};
  int beyond_icp = 0;
  for (const Pose2& moved : jumps) {
    const auto without = after_a_jump(false, moved);
    if ((without.pose.translation() - moved.translation()).norm() < 0.05 && without.matched)
      continue;
    ++beyond_icp;
    const auto u = after_a_jump(true, moved);
    EXPECT_TRUE(u.recovered) << moved.x << " " << moved.y << " " << moved.theta;
    EXPECT_EQ(u.status, TrackingStatus::kOk);
    EXPECT_NEAR(u.pose.x, moved.x, 0.02);
    EXPECT_NEAR(u.pose.y, moved.y, 0.02);
    EXPECT_NEAR(u.pose.theta, moved.theta, 0.01);
  }
  EXPECT_GE(beyond_icp, 1) << "no jump was beyond ICP: the test shows nothing";
}

// The front 180 degrees of a scan, as the carmen logs' lasers see.
LaserScan front_half(const LaserScan& scan) {
  LaserScan out = scan;
  out.clear();
  for (size_t i = 0; i < scan.size(); ++i) {
    if (std::abs(wrap_angle(scan.angles[i])) <= M_PI / 2)
      out.push_back(scan.ranges[i], scan.angles[i], scan.quality[i]);
  }
  return out;
}

// The robot drives 1 m and turns 0.6 rad; its odometry says so, but a wheel slipped on the
// way: the truth is `slip` further (in the robot's frame at the end).
ScanUpdate after_a_slip(bool search, const Pose2& slip) {
  MapperConfig c;
  c.search.enabled = search;
  Mapper mapper(c);
  const auto world = testing::hall();
  const Pose2 start(-4.0, -1.0, 0.2), step(1.0, 0.0, 0.6);
  mapper.on_odometry(0, Pose2());
  mapper.on_scan(stamped(front_half(testing::scan_of(world, start, 360)), 0));
  mapper.on_odometry(1'000'000, step);
  return mapper.on_scan(
      stamped(front_half(testing::scan_of(world, start * step * slip, 360, 0.01, 3)), 1'000'000));
}

TEST(Mapper, ThePriorSearchFindsTheSlipsThatLeadIcpIntoAnotherBasin) {
  // Slips turn more than they move (one wheel spins); a slip along a corridor would be a
  // position the scan cannot tell.
  const std::vector<Pose2> slips = {{0.0, 0.0, 0.3},    {0.0, 0.0, -0.3},    {0.1, 0.05, 0.35},
                                    {0.05, -0.1, -0.3}, {-0.05, 0.05, 0.25}, {0.0, 0.0, -0.35}};
  int beyond_icp = 0;
  for (const Pose2& slip : slips) {
    const Pose2 truth = Pose2(1.0, 0.0, 0.6) * slip;  // in the map frame
    const auto without = after_a_slip(false, slip);
    const bool icp_found = without.matched &&
                           (without.pose.translation() - truth.translation()).norm() < 0.03 &&
                           std::abs(wrap_angle(without.pose.theta - truth.theta)) < 0.01;
    const auto u = after_a_slip(true, slip);
    EXPECT_TRUE(u.matched) << slip.x << " " << slip.y << " " << slip.theta;
    EXPECT_NEAR(u.pose.x, truth.x, 0.03);
    EXPECT_NEAR(u.pose.y, truth.y, 0.03);
    EXPECT_NEAR(wrap_angle(u.pose.theta - truth.theta), 0.0, 0.01);
    if (icp_found) continue;
    ++beyond_icp;
    EXPECT_TRUE(u.searched) << "found by ICP from the prior alone?";
  }
  EXPECT_GE(beyond_icp, 1) << "ICP bridged every slip: the test shows nothing";
}

// Along a corridor nearly every position fits as well: the search must not move the match
// there (the prior keeps the length), however far it looks.
ScanUpdate along_a_corridor(bool search) {
  MapperConfig c;
  c.search.enabled = search;
  c.search.window_xy = c.search.window_xy_max;
  c.range_max = 8.0;  // the corridor's ends out of sight
  Mapper mapper(c);
  const auto corridor = sim::corridor_world();
  const Pose2 start = corridor.start * Pose2(10.0, 0.0, 0.0);
  mapper.on_odometry(0, Pose2());
  mapper.on_scan(stamped(testing::scan_of(corridor, start), 0));
  mapper.on_odometry(1'000'000, Pose2(0.3, 0.0, 0.0));
  return mapper.on_scan(
      stamped(testing::scan_of(corridor, start * Pose2(0.45, 0.0, 0.0), 650, 0.005, 2), 1'000'000));
}

TEST(Mapper, ThePriorSearchDoesNotSlideAlongACorridor) {
  const auto without = along_a_corridor(false);
  const auto with = along_a_corridor(true);
  EXPECT_TRUE(with.matched);
  EXPECT_FALSE(with.searched);
  EXPECT_NEAR(with.pose.x, without.pose.x, 1e-9);
}

TEST(Mapper, ThePriorSearchWindowGrowsWithTheOdometryStepUpToItsMaximum) {
  PriorSearchConfig c;
  const SearchWindow still = prior_search_window(c, Pose2());
  EXPECT_DOUBLE_EQ(still.xy, c.window_xy);
  EXPECT_DOUBLE_EQ(still.theta, c.window_theta);
  const SearchWindow step = prior_search_window(c, Pose2(0.5, 0.0, -0.4));
  EXPECT_DOUBLE_EQ(step.xy, c.window_xy + 0.5 * c.window_xy_per_m);
  EXPECT_DOUBLE_EQ(step.theta,
                   c.window_theta + 0.4 * c.window_theta_per_rad + 0.5 * c.window_theta_per_m);
  const SearchWindow far = prior_search_window(c, Pose2(20.0, 0.0, 3.0));
  EXPECT_DOUBLE_EQ(far.xy, c.window_xy_max);
  EXPECT_DOUBLE_EQ(far.theta, c.window_theta_max);
}

TEST(Mapper, OdometryThatStartsAfterTheFirstScansStartsWhereTheRobotIs) {
  MapperConfig c;
  c.initial_pose = {2.0, 15.0, 0.0};
  Mapper mapper(c);
  const auto office = sim::office_world();
  const Pose2 at = c.initial();
  const auto first = mapper.on_scan(stamped(testing::scan_of(office, at, 650, 0.005, 1), 0));
  EXPECT_NEAR(first.pose.x, 2.0, 1e-9);
  // The base's first reading comes now, from its own origin.
  mapper.on_odometry(100000, Pose2(0.0, 0.0, 0.0));
  const auto second = mapper.on_scan(stamped(testing::scan_of(office, at, 650, 0.005, 2), 100000));
  EXPECT_EQ(second.status, TrackingStatus::kOk);
  EXPECT_NEAR(second.pose.x, 2.0, 0.02);
  EXPECT_NEAR(second.pose.y, 15.0, 0.02);
  mapper.on_odometry(200000, Pose2(0.1, 0.0, 0.0));
  const auto third = mapper.on_scan(
      stamped(testing::scan_of(office, at * Pose2(0.1, 0.0, 0.0), 650, 0.005, 3), 200000));
  EXPECT_EQ(third.status, TrackingStatus::kOk);
  EXPECT_NEAR(third.pose.x, 2.1, 0.02);
}

TEST(Mapper, OdometryIsThePriorAndTheMatchCorrectsIt) {
  MapperConfig c;
  Mapper mapper(c);
  const auto office = sim::office_world();
  Pose2 truth = office.start;
  Pose2 odometry;
  double worst = 0.0;
  for (int i = 0; i < 30; ++i) {
    const int64_t t = i * 100000;
    mapper.on_odometry(t, odometry);
    const auto u = mapper.on_scan(stamped(testing::scan_of(office, truth, 650, 0.008, i), t));
    const Pose2 in_map = office.start.inverse() * truth;  // the map frame starts at the robot
    worst = std::max(worst, (u.pose.translation() - in_map.translation()).norm());
    const Pose2 step(0.05, 0.0, 0.03);
    truth = truth * step;
    odometry = odometry * Pose2(0.055, 0.003, 0.033);  // 10 % too long, and a drift
  }
  EXPECT_LT(worst, 0.03);
}

// The odometry teleports twice while the robot drives on: a 16-bit encoder counter of the left
// wheel wraps (65 536 ticks of a SLAMbot wheel: 36 m on one side, a 120 rad turn), and a 100 m
// jump (a driver restarted elsewhere). Neither may become a prior.
TEST(Mapper, ImpossibleOdometryStepsAreRefusedAndTheRobotStaysLocalised) {
  MapperConfig c;
  Mapper mapper(c);
  const auto office = sim::office_world();
  const double wrap_m = 65536 * M_PI * 0.0582 / (1000.0 / 3.0);
  const double wheelbase = 0.3;
  Pose2 truth = office.start;
  Pose2 odometry;
  double worst = 0.0;
  for (int i = 0; i < 40; ++i) {
    const int64_t t = i * 100000;
    if (i == 10) odometry = odometry * Pose2(-wrap_m / 2, 0.0, wrap_m / wheelbase);
    if (i == 25) odometry = odometry * Pose2(100.0, 0.0, 0.0);
    mapper.on_odometry(t, odometry);
    const auto u = mapper.on_scan(stamped(testing::scan_of(office, truth, 650, 0.008, i), t));
    const Pose2 in_map = office.start.inverse() * truth;
    worst = std::max(worst, (u.pose.translation() - in_map.translation()).norm());
    EXPECT_EQ(u.status, TrackingStatus::kOk) << "scan " << i;
    EXPECT_EQ(u.odometry_refused, i == 10 || i == 25) << "scan " << i;
    truth = truth * Pose2(0.05, 0.0, 0.03);
    odometry = odometry * Pose2(0.05, 0.0, 0.03);
  }
  EXPECT_LT(worst, 0.03);
  EXPECT_EQ(mapper.counts().odometry_refused, 2);
  EXPECT_EQ(mapper.counts().poor, 0);
  EXPECT_EQ(mapper.counts().scans(), 40);
}

// A log whose clock stands still (every stamp the same, as orebro's and belgioioso's in
// shared/): the robot goes 1.2 m between scans, as the carmen logs keep them, a step the 0.2 s
// minimum would refuse. The clock is found broken at its first step and the steps are taken;
// the scans judged so are counted.
TEST(Mapper, AClockThatStandsStillIsFoundBrokenAndTheOdometryStepsAreTaken) {
  MapperConfig c;
  Mapper mapper(c);
  const auto office = sim::office_world();
  const Pose2 step(1.2, 0.0, 0.0);
  Pose2 truth = office.start;
  Pose2 odometry;
  ScanUpdate u;
  const int scans = 20;
  for (int i = 0; i < scans; ++i) {
    mapper.on_odometry(0, odometry);
    u = mapper.on_scan(stamped(testing::scan_of(office, truth, 650, 0.008, i), 0));
    EXPECT_FALSE(u.odometry_refused) << "scan " << i;
    truth = truth * step;
    odometry = odometry * step;
  }
  const Pose2 last = office.start.inverse() * (truth * step.inverse());
  EXPECT_LT((u.pose.translation() - last.translation()).norm(), 0.05);
  EXPECT_EQ(mapper.counts().clock_broken, scans - 1);
}

// On a clock that has gone forward so far (at the first step a clock that goes back is all it
// has said: judged broken, ClockCheck).
TEST(Mapper, AScanEarlierThanTheLastIsNotMatchedFromItsOdometry) {
  MapperConfig c;
  Mapper mapper(c);
  const auto office = sim::office_world();
  for (int64_t t = 600'000; t <= 1'000'000; t += 100'000) {
    mapper.on_odometry(t, Pose2());
    mapper.on_scan(stamped(testing::scan_of(office, office.start), t));
  }
  // A clock that went back a second, with the odometry 0.05 m on: a step of no known length.
  mapper.on_odometry(0, Pose2(0.05, 0.0, 0.0));
  const auto u = mapper.on_scan(
      stamped(testing::scan_of(office, office.start * Pose2(0.05, 0.0, 0.0), 650, 0.005, 2), 0));
  EXPECT_TRUE(u.odometry_refused);
  EXPECT_EQ(u.status, TrackingStatus::kOk);
  EXPECT_NEAR(u.pose.x, 0.05, 0.02);
}

// Jitter: a scan stamped 50 ms before the last (the carmen logs have such) takes its odometry
// step as its prior; only a clock that went back further (above) does not.
TEST(Mapper, AScanStampedALittleBeforeTheLastTakesItsOdometryStep) {
  MapperConfig c;
  Mapper mapper(c);
  const auto office = sim::office_world();
  mapper.on_odometry(1'000'000, Pose2());
  mapper.on_scan(stamped(testing::scan_of(office, office.start), 1'000'000));
  const Pose2 step(0.05, 0.0, 0.1);
  mapper.on_odometry(950'000, step);
  const auto u = mapper.on_scan(
      stamped(testing::scan_of(office, office.start * step, 650, 0.005, 2), 950'000));
  EXPECT_FALSE(u.odometry_refused);
  EXPECT_NEAR(u.prior.theta, 0.1, 1e-9);
  EXPECT_EQ(u.status, TrackingStatus::kOk);
  EXPECT_NEAR(u.pose.theta, 0.1, 0.01);
}

TEST(Mapper, AMapFolderThatIsAFileOrHalfASaveIsRefusedBeforeAnythingIsWritten) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("slamnav-folder-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  EXPECT_NO_THROW(Mapper::check_map_folder(dir.string()));  // absent: created at the first save
  std::filesystem::create_directories(dir);
  EXPECT_NO_THROW(Mapper::check_map_folder(dir.string()));  // empty
  std::ofstream(dir / "map.cells") << "cells";
  try {
    Mapper::check_map_folder(dir.string());
    FAIL() << "half a save was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("holds map.cells but no map_from_odom.txt"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(dir / "map_from_odom.txt") << "0 0 0";
  EXPECT_NO_THROW(Mapper::check_map_folder(dir.string()));  // a whole save
  std::ofstream(dir / "file") << "x";
  EXPECT_THROW(Mapper::check_map_folder((dir / "file").string()), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

TEST(Mapper, ALoadedMapIsNotChangedWhenUpdatesAreOff) {
  MapperConfig c;
  Mapper mapper(c);
  const auto office = sim::office_world();
  mapper.on_odometry(0, Pose2());
  mapper.on_scan(testing::scan_of(office, office.start));
  const auto dir =
      std::filesystem::temp_directory_path() / ("slamnav-frozen-" + std::to_string(::getpid()));
  mapper.save(dir.string());
  MapperConfig frozen = c;
  frozen.update_map = false;
  Mapper localiser = Mapper::load(dir.string(), frozen);
  std::filesystem::remove_all(dir);
  const size_t before = localiser.map().reference_size();
  const Pose2 truth(0.3, 0.0, 0.0);  // in the map frame
  localiser.on_odometry(0, Pose2(0.28, 0.02, 0.0));
  const auto u = localiser.on_scan(testing::scan_of(office, office.start * truth, 650, 0.005, 2));
  EXPECT_NEAR(u.pose.x, truth.x, 0.02);
  EXPECT_NEAR(u.pose.y, truth.y, 0.02);
  EXPECT_EQ(localiser.map().reference_size(), before);
}

// A mapper restarted on its saved map gets a scan before the base's first odometry reaches it:
// that scan is not matched (it has no prior in the map), and the odometry frame stays where the
// save put it. It was matched from the map's origin and the frame moved there: lost for good.
TEST(Mapper, AResumedMapperWaitsForOdometryBeforeItMatches) {
  MapperConfig c;
  Mapper mapper(c);
  const auto office = sim::office_world();
  mapper.on_odometry(0, Pose2());
  mapper.on_scan(testing::scan_of(office, office.start));
  const auto dir =
      std::filesystem::temp_directory_path() / ("slamnav-resumed-" + std::to_string(::getpid()));
  mapper.save(dir.string());
  Mapper resumed = Mapper::load(dir.string(), c);
  std::filesystem::remove_all(dir);
  const size_t before = resumed.map().reference_size();
  const Pose2 truth(0.3, 0.05, 0.02);  // in the map frame, odometry frame = map frame
  const auto early =
      resumed.on_scan(stamped(testing::scan_of(office, office.start * truth, 650, 0.005, 2), 1000));
  EXPECT_EQ(early.status, TrackingStatus::kDegraded);
  EXPECT_TRUE(early.unplaced);
  EXPECT_EQ(resumed.map().reference_size(), before) << "an unplaced scan changed the map";
  EXPECT_NEAR(resumed.map_from_odom().x, mapper.map_from_odom().x, 1e-9);
  resumed.on_odometry(100000, truth);
  const auto u = resumed.on_scan(
      stamped(testing::scan_of(office, office.start * truth, 650, 0.005, 3), 100000));
  EXPECT_EQ(u.status, TrackingStatus::kOk);
  EXPECT_NEAR(u.pose.x, truth.x, 0.02);
  EXPECT_NEAR(u.pose.y, truth.y, 0.02);
}

TEST(Mapper, NanAndOutOfRangeSamplesAreDropped) {
  MapperConfig c;
  Mapper mapper(c);
  LaserScan scan;
  scan.range_max = 12.0f;
  scan.push_back(std::numeric_limits<float>::quiet_NaN(), 0.0f, 10);
  scan.push_back(1.0f, std::numeric_limits<float>::infinity(), 10);
  scan.push_back(0.05f, 0.1f, 10);  // on the robot
  scan.push_back(12.0f, 0.2f, 10);  // "no return"
  scan.push_back(2.0f, 0.3f, 10);
  EXPECT_EQ(mapper.scan_points(scan).size(), 1u);
}

TEST(Mapper, DeskewingUndoesTheMotionDuringARevolution) {
  MapperConfig c;
  Mapper mapper(c);
  // Odometry: 0.2 m forward in the 0.1 s before the revolution, so as much during it (constant
  // velocity). A sample at the end, 1 m ahead of the sensor then, is 1.2 m ahead of where the
  // scan started. What the odometry says after the scan's start is not waited for.
  mapper.on_odometry(0, Pose2());
  mapper.on_odometry(100000, Pose2(0.2, 0.0, 0.0));
  mapper.on_odometry(200000, Pose2(0.9, 0.0, 0.0));
  LaserScan scan;
  scan.utime = 100000;
  scan.scan_duration = 0.1f;
  scan.range_max = 25.0f;
  for (int i = 0; i < 10; ++i) scan.push_back(1.0f, 0.0f, 10);
  const auto points = mapper.scan_points(scan);
  ASSERT_EQ(points.size(), 10u);
  EXPECT_NEAR(points.front().x(), 1.0, 1e-9);
  EXPECT_NEAR(points.back().x(), 1.0 + 0.2 * 9 / 10, 1e-9);
}

// One odometry reading far out (a hostile or broken sender) among good ones: neither the prior
// nor the deskewing may take it (it crashed the mapper, indexing cells 1e10 away).
TEST(Mapper, OneOdometryReadingFarOutIsNeitherPriorNorDeskew) {
  MapperConfig c;
  Mapper mapper(c);
  const auto office = sim::office_world();
  for (int i = 0; i < 10; ++i) {
    const int64_t t = i * 100000;
    mapper.on_odometry(t, i == 5 ? Pose2(1e9, -1e9, 0.0) : Pose2());
    auto scan = stamped(testing::scan_of(office, office.start, 650, 0.008, i), t);
    scan.scan_duration = 0.1f;
    const auto u = mapper.on_scan(scan);
    EXPECT_LT(u.pose.translation().norm(), 0.02) << "scan " << i;
  }
}

// A burst of NaN odometry: matched from the last pose meanwhile, and back on the odometry once
// good readings resume (it made every later pose NaN, LOST for good).
TEST(Mapper, ABurstOfNanOdometryPassesAndGoodOdometryIsTakenAgain) {
  MapperConfig c;
  Mapper mapper(c);
  const auto office = sim::office_world();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Pose2 truth = office.start;
  Pose2 odometry;
  for (int i = 0; i < 30; ++i) {
    const int64_t t = i * 100000;
    const bool bad = i >= 5 && i < 12;
    mapper.on_odometry(t, bad ? Pose2(nan, nan, nan) : odometry);
    auto scan = stamped(testing::scan_of(office, truth, 650, 0.008, i), t);
    scan.scan_duration = 0.1f;  // deskewed from the odometry too
    const auto u = mapper.on_scan(scan);
    const Pose2 in_map = office.start.inverse() * truth;
    ASSERT_TRUE(std::isfinite(u.pose.x) && std::isfinite(u.pose.theta)) << "scan " << i;
    EXPECT_LT((u.pose.translation() - in_map.translation()).norm(), 0.03) << "scan " << i;
    EXPECT_EQ(u.status, TrackingStatus::kOk) << "scan " << i;
    if (i >= 14) {
      EXPECT_FALSE(u.odometry_refused) << "scan " << i;
    }
    truth = truth * Pose2(0.03, 0.0, 0.02);
    odometry = odometry * Pose2(0.03, 0.0, 0.02);
  }
}

}  // namespace
}  // namespace slamnav::mapper
