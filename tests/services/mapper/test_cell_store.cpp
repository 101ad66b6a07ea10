// Oracle: a row looked up or created at once (find_row, get_row) is, cell by cell, what find()
// and get() give, across block edges and negative coordinates, for both stores.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "mapper/cell_store.hpp"

namespace slamnav::mapper {
namespace {

struct RandomRow {
  int row, col_lo, col_hi;
};

RandomRow random_row(std::mt19937& rng) {
  std::uniform_int_distribution<int> coord(-25, 25), length(0, 17);
  const int col_lo = coord(rng);
  return {coord(rng), col_lo, col_lo + length(rng)};
}

// Writes a cell's own coordinates into it, so a wrong cell shows.
void mark(MapCell& m, const Cell& c) {
  m.own_point = c.col;
  m.nearest = c.row;
}

void expect_rows_match_cells(CellStore& by_row, CellStore& by_cell, uint32_t seed) {
  std::mt19937 rng(seed);
  for (int i = 0; i < 400; ++i) {
    const RandomRow r = random_row(rng);
    const auto n = static_cast<size_t>(r.col_hi - r.col_lo + 1);
    std::vector<MapCell*> written(n);
    by_row.get_row(r.row, r.col_lo, r.col_hi, written.data());
    for (int col = r.col_lo; col <= r.col_hi; ++col) {
      MapCell* expected = by_cell.get({col, r.row});
      MapCell* got = written[static_cast<size_t>(col - r.col_lo)];
      ASSERT_EQ(got == nullptr, expected == nullptr) << col << ", " << r.row;
      if (got == nullptr) continue;
      mark(*got, {col, r.row});
      mark(*expected, {col, r.row});
    }
    const RandomRow q = random_row(rng);
    std::vector<const MapCell*> read(static_cast<size_t>(q.col_hi - q.col_lo + 1));
    by_row.find_row(q.row, q.col_lo, q.col_hi, read.data());
    for (int col = q.col_lo; col <= q.col_hi; ++col) {
      const MapCell* expected = by_cell.find({col, q.row});
      const MapCell* got = read[static_cast<size_t>(col - q.col_lo)];
      ASSERT_EQ(got == nullptr, expected == nullptr) << col << ", " << q.row;
      if (got == nullptr) continue;
      EXPECT_EQ(got->own_point, expected->own_point) << col << ", " << q.row;
      EXPECT_EQ(got->nearest, expected->nearest) << col << ", " << q.row;
    }
  }
  EXPECT_EQ(by_row.bounds().min_col, by_cell.bounds().min_col);
  EXPECT_EQ(by_row.bounds().max_col, by_cell.bounds().max_col);
  EXPECT_EQ(by_row.bounds().min_row, by_cell.bounds().min_row);
  EXPECT_EQ(by_row.bounds().max_row, by_cell.bounds().max_row);
}

TEST(CellStore, SparseRowsAreTheCellsOneByOne) {
  for (const int block : {1, 3, 8, 20}) {
    SCOPED_TRACE(block);
    SparseCellStore by_row(block), by_cell(block);
    expect_rows_match_cells(by_row, by_cell, 11u + static_cast<uint32_t>(block));
  }
}

TEST(CellStore, DenseRowsAreTheCellsOneByOneAndStopAtTheWindow) {
  DenseCellStore by_row(-10, -12, 24), by_cell(-10, -12, 24);
  expect_rows_match_cells(by_row, by_cell, 5u);
}

}  // namespace
}  // namespace slamnav::mapper
