#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "slamnav/common/grid2.hpp"

using slamnav::Cell;
using slamnav::Grid2;
using slamnav::GridGeometry;

TEST(GridGeometry, WorldToCellFloorsNegativeCoordinates) {
  const GridGeometry g(0.05, {-15.0, -15.0}, 600, 600);
  EXPECT_EQ(g.world_to_cell({-15.0, -15.0}), (Cell{0, 0}));
  EXPECT_EQ(g.world_to_cell({0.0, 0.0}), (Cell{300, 300}));
  EXPECT_EQ(g.world_to_cell({-0.001, -0.001}), (Cell{299, 299}));
  EXPECT_EQ(g.world_to_cell({-15.01, 0.0}), (Cell{-1, 300}));
  EXPECT_FALSE(g.contains(g.world_to_cell({-15.01, 0.0})));
  EXPECT_FALSE(g.contains(g.world_to_cell({15.0, 0.0})));
  EXPECT_TRUE(g.contains(g.world_to_cell({14.99, 14.99})));
}

TEST(GridGeometry, CellCenterRoundTrips) {
  const GridGeometry g(0.05, {-2.0, 1.0}, 80, 40);
  for (int row = 0; row < g.height(); row += 3) {
    for (int col = 0; col < g.width(); col += 7) {
      const Cell c{col, row};
      EXPECT_EQ(g.world_to_cell(g.cell_center(c)), c);
      EXPECT_EQ(g.cell_of_index(g.index(c)), c);
    }
  }
  EXPECT_EQ(g.index({3, 2}), 2u * 80u + 3u);
}

TEST(GridGeometry, RejectsBadSizes) {
  EXPECT_THROW(GridGeometry(0.0, {0, 0}, 10, 10), std::invalid_argument);
  EXPECT_THROW(GridGeometry(-0.05, {0, 0}, 10, 10), std::invalid_argument);
  EXPECT_THROW(GridGeometry(0.05, {0, 0}, 0, 10), std::invalid_argument);
}

TEST(Grid2, StoresPerCell) {
  Grid2<int> grid(GridGeometry(1.0, {0, 0}, 4, 3), -1);
  EXPECT_EQ(grid.cells().size(), 12u);
  grid.at({2, 1}) = 7;
  EXPECT_EQ(grid[grid.geometry().index({2, 1})], 7);
  EXPECT_EQ(grid.at({1, 2}), -1);
  grid.fill(0);
  EXPECT_EQ(grid.at({2, 1}), 0);
}

TEST(Grid2, FillDiscSetsTheCellsWithinTheRadiusAndStaysInTheGrid) {
  Grid2<int> grid(GridGeometry(0.1, {0.0, 0.0}, 20, 20), 0);
  slamnav::fill_disc(grid, Cell{10, 10}, 3, 7);
  int set = 0;
  for (int v : grid.cells()) set += v == 7;
  EXPECT_EQ(set, 29);  // the lattice points with dc² + dr² <= 9
  EXPECT_EQ(grid.at({13, 10}), 7);
  EXPECT_EQ(grid.at({12, 12}), 7);  // 2² + 2² = 8
  EXPECT_EQ(grid.at({12, 13}), 0);  // 2² + 3² = 13
  Grid2<int> corner(GridGeometry(0.1, {0.0, 0.0}, 20, 20), 0);
  slamnav::fill_disc(corner, Cell{0, 0}, 3,
                     1);  // the quarter inside the grid, nothing written outside
  int in_corner = 0;
  for (int v : corner.cells()) in_corner += v;
  EXPECT_EQ(in_corner, 11);
}

namespace {

struct Crossing {
  slamnav::Cell cell;
  double t;
};

std::vector<Crossing> crossings(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                std::vector<std::pair<slamnav::Cell, slamnav::Cell>>* corners) {
  std::vector<Crossing> out;
  slamnav::walk_cells_crossed(
      a, b,
      [&](const slamnav::Cell& c, double t) {
        out.push_back({c, t});
        return true;
      },
      [&](const slamnav::Cell& s1, const slamnav::Cell& s2) {
        if (corners) corners->emplace_back(s1, s2);
        return true;
      });
  return out;
}

}  // namespace

// Oracle: a dense sampling of a random segment (which almost surely meets no corner) finds the
// same cells in the same order, and each cell's t is where the samples leave it.
TEST(WalkCellsCrossed, VisitsTheCellsADenseSamplingFindsInOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
    std::vector<slamnav::Cell> sampled;
    std::vector<double> left;
    const int n = 200000;
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const Eigen::Vector2d p = a + t * (b - a);
      const slamnav::Cell c{static_cast<int>(std::floor(p.x())),
                            static_cast<int>(std::floor(p.y()))};
      if (sampled.empty() || !(sampled.back() == c)) {
        if (!sampled.empty()) left.push_back(t);
        sampled.push_back(c);
      }
    }
    left.push_back(1.0);
    const auto walked = crossings(a, b, nullptr);
    ASSERT_EQ(walked.size(), sampled.size()) << "trial " << trial;
    for (size_t i = 0; i < walked.size(); ++i) {
      EXPECT_EQ(walked[i].cell, sampled[i]) << "trial " << trial << " cell " << i;
      EXPECT_NEAR(walked[i].t, left[i], 2.0 / n) << "trial " << trial << " cell " << i;
    }
  }
}

TEST(WalkCellsCrossed, ADiagonalThroughCornersAsksAboutBothSideCellsAndCanBeStopped) {
  std::vector<std::pair<slamnav::Cell, slamnav::Cell>> corners;
  const auto walked = crossings({0.5, 0.5}, {3.5, -2.5}, &corners);
  ASSERT_EQ(walked.size(), 4u);
  EXPECT_EQ(walked[1].cell, (slamnav::Cell{1, -1}));
  EXPECT_DOUBLE_EQ(walked[0].t, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(walked[3].t, 1.0);
  ASSERT_EQ(corners.size(), 3u);
  EXPECT_EQ(corners[0].first, (slamnav::Cell{1, 0}));
  EXPECT_EQ(corners[0].second, (slamnav::Cell{0, -1}));
  int visited = 0;
  const bool ran = slamnav::walk_cells_crossed(
      {0.5, 0.5}, {3.5, 3.5},
      [&](const slamnav::Cell&, double) {
        ++visited;
        return true;
      },
      [](const slamnav::Cell&, const slamnav::Cell&) { return false; });
  EXPECT_FALSE(ran);
  EXPECT_EQ(visited, 1);
}

TEST(WalkCellsCrossed, ASegmentInsideOneCellVisitsItOnce) {
  const auto walked = crossings({2.2, 3.7}, {2.9, 3.1}, nullptr);
  ASSERT_EQ(walked.size(), 1u);
  EXPECT_EQ(walked[0].cell, (slamnav::Cell{2, 3}));
  EXPECT_EQ(walked[0].t, 1.0);
}
