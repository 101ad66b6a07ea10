// Submap walls drawn ahead in the background are the walls drawn when asked; the cache keeps the
// ones asked for last.
#include <gtest/gtest.h>

#include <memory>

#include "mapper/submap_walls.hpp"
#include "scan_fixtures.hpp"

namespace slamnav::mapper {
namespace {

std::vector<ScanToDraw> hall_scans(double x0) {
  const sim::World world = testing::hall();
  std::vector<ScanToDraw> scans;
  for (int i = 0; i < 6; ++i) {
    const Pose2 pose(x0 + 0.4 * i, 0.2 * i, 0.1 * i);
    auto points = std::make_shared<const std::vector<Eigen::Vector2d>>(
        robot_frame_points(testing::scan_of(world, pose, 360, 0.01, static_cast<unsigned>(i))));
    scans.push_back({pose, Eigen::Vector2d(0.1, 0.0), points});
  }
  return scans;
}

// Counts the drawings it is asked for.
struct CountedScans {
  std::vector<ScanToDraw> scans;
  int asked = 0;
  SubmapWalls::Scans fn() {
    return [this] {
      ++asked;
      return scans;
    };
  }
};

void expect_same_map(const ScanMap& a, const ScanMap& b) {
  ASSERT_EQ(a.reference().size(), b.reference().size());
  for (size_t i = 0; i < a.reference().size(); ++i) {
    EXPECT_EQ(a.reference()[i].position, b.reference()[i].position) << i;
    EXPECT_EQ(a.reference()[i].normal, b.reference()[i].normal) << i;
  }
  for (double x = -12.0; x <= 12.0; x += 0.37) {
    for (double y = -8.0; y <= 8.0; y += 0.41) {
      const ReferencePoint* pa = a.nearest({x, y});
      const ReferencePoint* pb = b.nearest({x, y});
      ASSERT_EQ(pa == nullptr, pb == nullptr) << x << ", " << y;
      if (pa != nullptr) {
        EXPECT_EQ(pa - a.reference().data(), pb - b.reference().data());
      }
    }
  }
}

TEST(SubmapWalls, WallsDrawnAheadAreTheWallsDrawnWhenAsked) {
  MapConfig how;
  how.ray_clearing = false;
  CountedScans scans{hall_scans(-3.0)};
  ScanMap by_hand(how);
  for (const auto& d : scans.scans) draw_scan(by_hand, d.pose, d.sensor, *d.points);
  by_hand.refresh_normals();
  ASSERT_GT(by_hand.reference_size(), 500u);

  SubmapWalls ahead(how, 4), when_asked(how, 4);
  ahead.prepare(7, scans.fn());
  expect_same_map(ahead.walls(7, scans.fn()), by_hand);
  EXPECT_EQ(scans.asked, 1);  // prepare's drawing was used
  expect_same_map(when_asked.walls(7, scans.fn()), by_hand);
  EXPECT_EQ(scans.asked, 2);
}

TEST(SubmapWalls, KeepsTheWallsAskedForLast) {
  MapConfig how;
  how.ray_clearing = false;
  std::vector<CountedScans> submaps;
  for (int s = 0; s < 4; ++s) submaps.push_back({hall_scans(-6.0 + 2.0 * s)});
  SubmapWalls walls(how, 2);
  walls.prepare(0, submaps[0].fn());
  walls.prepare(1, submaps[1].fn());
  walls.walls(0, submaps[0].fn());    // 0 is now the more recent
  walls.prepare(2, submaps[2].fn());  // 1 goes
  EXPECT_EQ(walls.held(), 2u);
  walls.walls(0, submaps[0].fn());
  walls.walls(2, submaps[2].fn());
  walls.walls(1, submaps[1].fn());  // drawn again
  EXPECT_EQ(submaps[0].asked, 1);
  EXPECT_EQ(submaps[2].asked, 1);
  EXPECT_EQ(submaps[1].asked, 2);
  EXPECT_EQ(walls.held(), 2u);
}

}  // namespace
}  // namespace slamnav::mapper
