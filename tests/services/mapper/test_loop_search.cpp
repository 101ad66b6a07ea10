// Branch-and-bound loop search: the exact optimum of the exhaustive search, found far from the
// guess, and nothing claimed where the scan does not fit.
#include <gtest/gtest.h>

#include "mapper/loop_search.hpp"
#include "mapper/mapper.hpp"
#include "scan_fixtures.hpp"

namespace slamnav::mapper {
namespace {

// The map from one scan at `first`: its frame is the robot's there.
struct Fixture {
  Mapper mapper{MapperConfig{}};
  sim::World room = testing::test_room();
  Pose2 first{-0.5, 0.2, 0.3};
  Fixture() { mapper.on_scan(testing::scan_of(room, first, 650, 0.005, 1)); }
  // A scan taken at `pose` (map frame), as points in the robot frame.
  std::vector<Eigen::Vector2d> points_at(const Pose2& pose, size_t keep = 100) {
    const auto all = mapper.scan_points(testing::scan_of(room, first * pose, 650, 0.005, 2));
    std::vector<Eigen::Vector2d> some;
    for (size_t i = 0; i < all.size(); i += std::max<size_t>(1, all.size() / keep))
      some.push_back(all[i]);
    return some;
  }
};

TEST(LoopSearch, FindsTheScanFarFromTheGuessAsTheExhaustiveSearchDoes) {
  Fixture f;
  const SubmapSearchGrid grid(f.mapper.map(), {Eigen::Vector2d::Zero()}, 10.0, 0.05, 6, 0.05);
  const Pose2 truth(0.6, -0.4, -0.5);
  const auto points = f.points_at(truth);
  const Pose2 guess(truth.x + 0.62, truth.y - 0.43, truth.theta + 0.21);
  const LoopSearchWindow window{1.0, 0.3};
  const auto fast = grid.search(points, guess, window, 0.3);
  const auto slow = grid.search_exhaustively(points, guess, window);
  ASSERT_TRUE(fast.found);
  EXPECT_DOUBLE_EQ(fast.score, slow.score) << "branch and bound prunes only what cannot win";
  EXPECT_NEAR(fast.pose.x, truth.x, 0.06);
  EXPECT_NEAR(fast.pose.y, truth.y, 0.06);
  EXPECT_NEAR(wrap_angle(fast.pose.theta - truth.theta), 0.0, 0.03);
  EXPECT_GT(fast.score, 0.7);
}

TEST(LoopSearch, ClaimsNothingOutsideTheWindowOrBelowTheMinimum) {
  Fixture f;
  const SubmapSearchGrid grid(f.mapper.map(), {Eigen::Vector2d::Zero()}, 10.0, 0.05, 6, 0.05);
  const Pose2 truth(0.6, -0.4, -0.5);
  const auto points = f.points_at(truth);
  const auto far = grid.search(points, Pose2(truth.x + 0.9, truth.y, truth.theta), {0.3, 0.1}, 0.8);
  EXPECT_FALSE(far.found) << "the true pose lies outside a 0.3 m window";
  std::vector<Eigen::Vector2d> shifted;  // a room of another shape: half the points moved
  for (size_t i = 0; i < points.size(); ++i)
    shifted.push_back(points[i] + Eigen::Vector2d(i % 2 ? 0.0 : 0.7, 0.0));
  const auto other = grid.search(shifted, truth, {0.5, 0.2}, 0.8);
  EXPECT_FALSE(other.found);
}

TEST(LoopSearch, NoPoseOfTheWindowBeatsTheReportedOne) {
  Fixture f;
  const SubmapSearchGrid grid(f.mapper.map(), {Eigen::Vector2d::Zero()}, 10.0, 0.05, 6, 0.05);
  const auto points = f.points_at(Pose2(0.1, 0.1, 0.0));
  const auto best = grid.search(points, Pose2(0.2, 0.0, 0.05), {0.4, 0.15}, 0.0);
  for (double dx = -0.4; dx <= 0.4; dx += 0.1)
    for (double dy = -0.4; dy <= 0.4; dy += 0.1)
      EXPECT_LE(grid.score(points, Pose2(0.2 + dx, dy, best.pose.theta)), best.score + 1e-12);
}

// A resume counts the grids it will build from the scans' points: never less than a grid takes,
// and within a cell each side (a reference point is its cell's first point, not its outermost).
TEST(SubmapSearchGrid, ItsBytesCountedFromTheScansPointsBoundWhatItTakes) {
  Fixture f;
  const auto points = f.points_at(Pose2(), 10000);  // the map frame is the robot's at `first`
  const double margin = f.mapper.map().config().nearest_radius;
  for (double reach : {10.0, 2.0}) {
    const SubmapSearchGrid grid(f.mapper.map(), {Eigen::Vector2d::Zero()}, reach, 0.05, 6, 0.05);
    const double counted =
        SubmapSearchGrid::bytes_over(points, {Eigen::Vector2d::Zero()}, reach, margin, 0.05, 6);
    const auto taken = static_cast<double>(grid.memory_bytes());
    EXPECT_GE(counted, taken) << "reach " << reach;
    const double side = std::sqrt(taken / 6.0);
    EXPECT_LE(counted, 6.0 * (side + 2.0) * (side + 2.0)) << "reach " << reach;
  }
}

}  // namespace
}  // namespace slamnav::mapper
