#include <gtest/gtest.h>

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
