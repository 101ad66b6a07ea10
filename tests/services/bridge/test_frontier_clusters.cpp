#include "bridge/frontier_clusters.hpp"

#include <gtest/gtest.h>

namespace slamnav::bridge {
namespace {

// A 20 x 10 grid at 0.1 m: free columns [0, free_cols), unknown beyond.
OccupancyMap half_seen(int free_cols) {
  OccupancyMap map(GridGeometry(0.1, {0.0, 0.0}, 20, 10), kCellUnknown);
  for (int row = 0; row < 10; ++row)
    for (int col = 0; col < free_cols; ++col) map.at({col, row}) = kCellFree;
  return map;
}

TEST(FrontierClusters, TheBorderOfTheSeenAreaIsOneClusterAtItsMiddle) {
  const auto clusters = frontier_clusters(half_seen(8), 5);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].cells, 10);  // column 7, every row
  EXPECT_NEAR(clusters[0].centroid.x(), 0.75, 1e-9);
  EXPECT_NEAR(clusters[0].centroid.y(), 0.5, 1e-9);
}

TEST(FrontierClusters, AWallSplitsTheBorderAndSmallClustersAreLeftOut) {
  OccupancyMap map = half_seen(8);
  for (int col = 0; col < 8; ++col) map.at({col, 3}) = kCellOccupied;  // rows 0-2 | 4-9
  const auto clusters = frontier_clusters(map, 4);
  ASSERT_EQ(clusters.size(), 1u);  // rows 4-9 (6 cells); rows 0-2 (3 cells) are too small
  EXPECT_EQ(clusters[0].cells, 6);
  EXPECT_EQ(frontier_clusters(map, 3).size(), 2u);
  EXPECT_EQ(frontier_clusters(map, 3)[0].cells, 6);  // largest first
}

TEST(FrontierClusters, AClosedRoomHasNone) {
  OccupancyMap map(GridGeometry(0.1, {0.0, 0.0}, 10, 10), kCellFree);
  for (int i = 0; i < 10; ++i) {
    map.at({i, 0}) = map.at({i, 9}) = kCellOccupied;
    map.at({0, i}) = map.at({9, i}) = kCellOccupied;
  }
  EXPECT_TRUE(frontier_clusters(map, 1).empty());
}

}  // namespace
}  // namespace slamnav::bridge
