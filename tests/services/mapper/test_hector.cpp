// Hector's pieces beside their files: the log-odds grid (interpolation against a finite
// difference oracle, growth keeps what was drawn), Gauss-Newton (finds a displaced scan's
// pose in a drawn room), and the mapper (tracks a drive with no odometry at all).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/LU>
#include <cmath>

#include "mapper/hector.hpp"
#include "mapper/hector_matcher.hpp"
#include "mapper/log_odds_grid.hpp"
#include "scan_fixtures.hpp"

using slamnav::LaserScan;
using slamnav::Pose2;
using slamnav::mapper::HectorConfig;
using slamnav::mapper::HectorMapper;
using slamnav::mapper::HectorPyramid;
using slamnav::mapper::LogOddsGrid;
using slamnav::mapper::LogOddsUpdate;
using slamnav::mapper::MapperConfig;

namespace {

// The scan's end points in the robot frame (sensor at the robot's origin).
std::vector<Eigen::Vector2d> points_of(const LaserScan& scan) {
  std::vector<Eigen::Vector2d> points;
  for (size_t i = 0; i < scan.size(); ++i)
    if (std::isfinite(scan.ranges[i]) && scan.ranges[i] > 0.1f)
      points.emplace_back(scan.ranges[i] * std::cos(scan.angles[i]),
                          scan.ranges[i] * std::sin(scan.angles[i]));
  return points;
}

LogOddsGrid drawn_room(double resolution) {
  LogOddsGrid grid(resolution);
  const auto points = points_of(slamnav::testing::scan_of(slamnav::testing::test_room(), Pose2()));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(grid.draw(Eigen::Vector2d::Zero(), points, {}));
  return grid;
}

}  // namespace

TEST(LogOddsGrid, GradientIsTheValuesDerivative) {
  const LogOddsGrid grid = drawn_room(0.05);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-1.9, 1.9), y(-1.4, 1.4);
  const double h = 1e-5;
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2d p(x(rng), y(rng));
    const auto s = grid.sample(p);
    const double dx = (grid.sample(p + Eigen::Vector2d(h, 0)).value -
                       grid.sample(p - Eigen::Vector2d(h, 0)).value) /
                      (2 * h);
    const double dy = (grid.sample(p + Eigen::Vector2d(0, h)).value -
                       grid.sample(p - Eigen::Vector2d(0, h)).value) /
                      (2 * h);
    // Away from cell boundaries, where the bilinear patch is smooth.
    const Eigen::Vector2d u = grid.geometry().to_cell_units(p) - Eigen::Vector2d(0.5, 0.5);
    const Eigen::Vector2d f = u - u.array().floor().matrix();
    if (f.minCoeff() < 1e-3 || f.maxCoeff() > 1 - 1e-3) continue;
    ASSERT_NEAR(s.gradient.x(), dx, 1e-4) << p.transpose();
    ASSERT_NEAR(s.gradient.y(), dy, 1e-4) << p.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 1900);
}

TEST(LogOddsGrid, WallsAreOccupiedFreeSpaceFreeAndUnknownHalf) {
  const LogOddsGrid grid = drawn_room(0.05);
  const auto& g = grid.geometry();
  EXPECT_GT(grid.probability(g.world_to_cell({1.99, 0.0})) +
                grid.probability(g.world_to_cell({2.01, 0.0})),
            0.9);
  EXPECT_LT(grid.probability(g.world_to_cell({1.0, 0.0})), 0.3);
  EXPECT_DOUBLE_EQ(grid.probability(g.world_to_cell({3.0, 0.0})), 0.5);
  EXPECT_DOUBLE_EQ(grid.sample({500.0, 0.0}).value, 0.0);
}

TEST(LogOddsGrid, GrowingKeepsWhatWasDrawn) {
  LogOddsGrid grid = drawn_room(0.05);
  const auto before = grid.probability(grid.geometry().world_to_cell({-2.0, 0.3}));
  EXPECT_TRUE(grid.draw({30.0, -40.0}, {{31.0, -40.0}}, {}));
  EXPECT_DOUBLE_EQ(grid.probability(grid.geometry().world_to_cell({-2.0, 0.3})), before);
  EXPECT_GT(grid.probability(grid.geometry().world_to_cell({31.0, -40.0})), 0.8);
  EXPECT_FALSE(grid.draw({0.0, 0.0}, {{1e6, 0.0}}, {})) << "a grid 20 km wide is refused";
}

// A beam with a margin passes no cell within it of its end: those stay unknown, the cells
// before it are free and its end is occupied; cleared to its end, the cells just before it
// are free.
TEST(LogOddsGrid, ABeamPassesNoCellWithinItsMarginOfItsEnd) {
  LogOddsUpdate with_margin;
  with_margin.end_margin = 0.02;
  with_margin.end_margin_fraction = 0.02;  // 10 cm at 5 m
  for (const LogOddsUpdate& update : {LogOddsUpdate{}, with_margin}) {
    LogOddsGrid grid(0.025);
    const Eigen::Vector2d sensor(0.0, 0.0125);
    ASSERT_TRUE(grid.draw(sensor, {{5.0125, 0.0125}}, update));
    const auto p = [&](double x) {
      return grid.probability(grid.geometry().world_to_cell({x, 0.0125}));
    };
    EXPECT_GT(p(5.0125), 0.5) << "the end";
    EXPECT_LT(p(4.8), 0.5) << "before the margin";
    for (double x : {4.9375, 4.9625, 4.9875}) {
      if (update.end_margin > 0.0)
        EXPECT_DOUBLE_EQ(p(x), 0.5) << x << " m lies within the margin";
      else
        EXPECT_LT(p(x), 0.5) << x << " m: cleared to the end";
    }
  }
}

namespace {

// A point is drawn into the cell it falls in and read back at that cell's centre: a match is
// exact to within half a cell, and exact when the walls lie at cell centres. The room is seen
// from its origin, drawn with the map frame `offset` from the world's, and seen again from
// `truth` (world frame).
void expect_finds(const Pose2& offset, const Pose2& truth, double tolerance) {
  HectorConfig config;
  HectorPyramid pyramid(config);
  const auto world = slamnav::testing::test_room();
  pyramid.draw(offset, Eigen::Vector2d::Zero(),
               points_of(slamnav::testing::scan_of(world, Pose2())));
  const auto fit = pyramid.match(points_of(slamnav::testing::scan_of(world, truth)), offset);
  const Pose2 expected = offset * truth;
  EXPECT_NEAR(fit.pose.x, expected.x, tolerance);
  EXPECT_NEAR(fit.pose.y, expected.y, tolerance);
  EXPECT_NEAR(fit.pose.theta, expected.theta, 0.005);
  EXPECT_LT(fit.residual_rms, 0.3);
  const Eigen::Matrix3d cov = slamnav::mapper::fit_covariance(fit);
  EXPECT_GT(cov.determinant(), 0.0);
  EXPECT_LT(cov.diagonal().maxCoeff(), 1e-3);
}

}  // namespace

TEST(HectorMatcher, GaussNewtonFindsADisplacedScansPose) {
  // The room's walls at x = +-2, y = +-1.5: on the 5 cm cells' boundaries with no offset, at
  // their centres with (0.025, 0.025).
  expect_finds(Pose2(), Pose2(0.12, -0.08, 0.06), 0.025 + 0.01);
  expect_finds(Pose2(0.025, 0.025, 0.0), Pose2(0.12, -0.08, 0.06), 0.01);
  expect_finds(Pose2(0.025, 0.025, 0.0), Pose2(-0.2, 0.15, -0.15), 0.01);
}

TEST(HectorMapper, TracksADriveRoundTheRingWithNoOdometry) {
  MapperConfig config;
  HectorMapper mapper(config);
  const auto world = slamnav::testing::ring_world();
  // ring_path's steps (0.25 m, 15 degrees at corners) in tenths: 0.25 m/s and 15 deg/s at the
  // 10 Hz of a scan, as the robots here drive; Hector has no odometry to bridge longer steps.
  const auto coarse = slamnav::testing::ring_path();
  std::vector<Pose2> path;
  for (size_t i = 0; i + 1 < coarse.size(); ++i)
    for (int k = 0; k < 10; ++k)
      path.push_back(slamnav::interpolate(coarse[i], coarse[i + 1], k / 10.0));
  const Pose2 start = path.front();
  double worst = 0.0;
  int64_t utime = 1'000'000;
  for (const Pose2& truth : path) {
    LaserScan scan = slamnav::testing::scan_of(world, truth, 650, 0.005);
    scan.utime = utime += 100'000;
    const auto u = mapper.on_scan(scan);
    // The map frame is the first scan's pose.
    const Pose2 expected = start.inverse() * truth;
    worst = std::max(worst, (u.pose.translation() - expected.translation()).norm());
  }
  // No loop closure: the error grows along the 60 m; it must stay small and bounded.
  EXPECT_LT(worst, 0.3);
  EXPECT_EQ(mapper.counts().poor, 0);
  EXPECT_GT(mapper.hector_counts().map_updates, 50);
}

// With a live map the drawn scans are not kept a second time: render() is the live map, and
// the mapper's memory is its grids alone; without one, render() draws the kept scans alike.
TEST(HectorMapper, ALiveMapIsTheRenderedMapAndNoScansAreKeptBeside) {
  MapperConfig config;
  HectorMapper live(config, slamnav::mapper::LiveMap::kOn);
  HectorMapper kept(config, slamnav::mapper::LiveMap::kOff);
  const auto world = slamnav::testing::ring_world();
  const auto path = slamnav::testing::ring_path();
  int64_t utime = 1'000'000;
  for (size_t i = 0; i < 20; ++i) {
    LaserScan scan = slamnav::testing::scan_of(world, path[i], 650, 0.0);
    scan.utime = utime += 1'000'000;
    live.on_scan(scan);
    kept.on_scan(scan);
  }
  ASSERT_GT(live.hector_counts().map_updates, 3);
  EXPECT_EQ(live.memory_bytes(), live.pyramid().memory_bytes());
  EXPECT_GT(kept.memory_bytes(), kept.pyramid().memory_bytes());
  EXPECT_EQ(live.render().reference_size(), live.map().reference_size());
  EXPECT_EQ(live.render().reference_size(), kept.render().reference_size());
}

// A clock whose stamps come in threes (t, t, t, t + 3 periods, ...; as a log printing too few
// digits) is broken, and each scan is matched from the last pose moved on by one step: scaling
// the step by the stamps gave no motion to every third scan (a stamp repeated after a jump),
// whose match then started a whole step behind where it ended.
TEST(HectorMapper, ABrokenClocksScansAreMatchedFromOneStepOnEach) {
  MapperConfig config;
  HectorMapper mapper(config);
  const auto world = slamnav::testing::ring_world();
  const auto coarse = slamnav::testing::ring_path();
  double prior_off = 0.0;  // the priors' distance from where their matches ended, summed
  const size_t scans = 100;
  for (size_t i = 0; i < scans; ++i) {
    const Pose2 truth = slamnav::interpolate(coarse[i / 2], coarse[i / 2 + 1], (i % 2) / 2.0);
    LaserScan scan = slamnav::testing::scan_of(world, truth, 650, 0.0);
    scan.utime = 1'000'000 + static_cast<int64_t>(i / 3) * 300'000;
    const auto u = mapper.on_scan(scan);
    if (i >= 2) prior_off += (u.prior.translation() - u.pose.translation()).norm();
  }
  EXPECT_GT(mapper.counts().clock_broken, 90);
  // The steps are 12.5 cm: a third of the priors a step behind is 4 cm on average.
  EXPECT_LT(prior_off / (scans - 2), 0.015) << prior_off / (scans - 2);
  EXPECT_EQ(mapper.counts().poor, 0);
}
