// The matchers recover known offsets, on synthetic scans and on real RPLIDAR C1 scans.
#include <gtest/gtest.h>

#include "evaluation/readers.hpp"
#include "mapper/mapper.hpp"
#include "scan_fixtures.hpp"

namespace slamnav::mapper {
namespace {

using testing::scan_of;

// A map made of one scan taken at `pose`.
ScanMap map_from(const LaserScan& scan, const Pose2& pose, const MapperConfig& config) {
  Mapper m(config);
  ScanMap map(config.map);
  std::vector<Eigen::Vector2d> world;
  transform_points(pose, m.scan_points(scan), world);
  map.integrate(pose.translation(), world, true);
  map.refresh_normals();
  return map;
}

class MatcherTest : public ::testing::TestWithParam<std::string> {
 protected:
  MapperConfig config() const {
    MapperConfig c;
    c.match.matcher = GetParam();
    return c;
  }
  void expect_near(const Pose2& got, const Pose2& want, double xy, double theta) {
    EXPECT_NEAR(got.x, want.x, xy);
    EXPECT_NEAR(got.y, want.y, xy);
    EXPECT_NEAR(wrap_angle(got.theta - want.theta), 0.0, theta);
  }
};

TEST_P(MatcherTest, RecoversAKnownOffsetOnTheSameScan) {
  const auto world = sim::office_world();
  const Pose2 truth = world.start;
  const auto scan = scan_of(world, truth);
  const auto c = config();
  const ScanMap map = map_from(scan, truth, c);
  auto matcher = make_matcher(c.match);
  const Mapper m(c);
  const auto result = matcher->match(map, m.scan_points(scan), truth * Pose2(0.12, -0.10, 0.06));
  expect_near(result.pose, truth, 0.01, 0.005);
  EXPECT_GT(result.fit.quality, 0.9);
}

TEST_P(MatcherTest, RecoversTheMotionBetweenTwoNoisyScans) {
  const auto world = sim::office_world();
  const Pose2 first = world.start;
  const Pose2 second = first * Pose2(0.25, 0.05, 0.1);
  const auto c = config();
  const ScanMap map = map_from(scan_of(world, first, 650, 0.008, 1), first, c);
  const Mapper m(c);
  auto matcher = make_matcher(c.match);
  const auto result = matcher->match(map, m.scan_points(scan_of(world, second, 650, 0.008, 2)),
                                     second * Pose2(-0.1, 0.08, -0.04));
  expect_near(result.pose, second, 0.02, 0.01);
}

// Real RPLIDAR C1 data: one unit's scan of a kitchenette matched against itself, moved.
TEST_P(MatcherTest, RecoversAKnownOffsetOnARealScan) {
  const auto data =
      eval::read_dataset(std::string(SLAMNAV_DATASETS) +
                         "/rplidar-c1-static/kitchenette__scans_2025-09-04-16-43-09.json");
  ASSERT_GT(data.scan_count(), 0u);
  const LaserScan* scan = nullptr;
  for (const auto& e : data.events) {
    if (e.kind == eval::Event::Kind::kScan) {
      scan = &e.scan;
      break;
    }
  }
  ASSERT_NE(scan, nullptr);
  const auto c = config();
  const ScanMap map = map_from(*scan, Pose2(), c);
  const Mapper m(c);
  const auto points = m.scan_points(*scan);
  ASSERT_GT(points.size(), 150u);
  auto matcher = make_matcher(c.match);
  const auto result = matcher->match(map, points, Pose2(0.06, 0.05, -0.03));
  expect_near(result.pose, Pose2(), 0.01, 0.005);
}

TEST_P(MatcherTest, AScanOfAnotherPlaceIsAPoorMatch) {
  const auto c = config();
  const auto office = sim::office_world();
  const ScanMap map = map_from(scan_of(office, office.start), office.start, c);
  const auto corridor = sim::corridor_world();
  const Mapper m(c);
  auto matcher = make_matcher(c.match);
  const auto result =
      matcher->match(map, m.scan_points(scan_of(corridor, corridor.start)), office.start);
  EXPECT_LT(result.fit.quality, c.match.min_quality);
}

INSTANTIATE_TEST_SUITE_P(Matchers, MatcherTest, ::testing::Values("icp", "icp-pcl"),
                         [](const auto& p) {
                           return p.param == "icp" ? std::string("ours") : std::string("pcl");
                         });

TEST(Matcher, UnknownNameIsRefused) {
  MatchConfig c;
  c.matcher = "ndt";
  EXPECT_THROW(make_matcher(c), std::invalid_argument);
}

TEST(CorrelativeSearch, FindsAPoseFarOutsideTheIcpBasin) {
  const auto world = sim::office_world();
  const Pose2 truth = world.start;
  MapperConfig c;
  const ScanMap map = map_from(scan_of(world, truth), truth, c);
  const Mapper m(c);
  const Pose2 found =
      correlative_search(map, m.scan_points(scan_of(world, truth)), truth * Pose2(0.4, -0.35, 0.3),
                         recovery_window(c.recovery));
  EXPECT_NEAR(found.x, truth.x, 0.06);
  EXPECT_NEAR(found.y, truth.y, 0.06);
  EXPECT_NEAR(wrap_angle(found.theta - truth.theta), 0.0, 0.03);
}

}  // namespace
}  // namespace slamnav::mapper
