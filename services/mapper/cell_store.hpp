#pragma once
// Where the map's cells live. Cell (col, row) covers [col*res, (col+1)*res) x [row*res, ...)
// in the map frame, for any integers: the map has no fixed origin or size.
//  - SparseCellStore: 1 x 1 m blocks in a hash map, created on first write; memory grows
//    with the explored area (the thesis's 600 x 600 matrix could not grow).
//  - DenseCellStore: one fixed window, as the thesis had; writes outside it are dropped.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <unordered_map>
#include <vector>

#include "slamnav/common/grid2.hpp"

namespace slamnav::mapper {

struct MapCell {
  uint16_t hits = 0;        // beam ends seen in this cell (saturates)
  bool traversed = false;   // the robot's body was here (ScanMap::integrate; not saved)
  float log_odds = 0.0f;    // occupancy evidence: hits raise it, beams passing lower it
  int32_t own_point = -1;   // the reference point this cell contributed (first seen here)
  int32_t nearest = -1;     // reference point nearest to this cell's centre, within reach
  float nearest_d2 = 0.0f;  // its squared distance (m^2), valid when nearest >= 0
};

struct CellBounds {
  int min_col = 0, min_row = 0, max_col = -1, max_row = -1;  // inclusive; empty when max < min
  bool empty() const { return max_col < min_col || max_row < min_row; }
  void include(const Cell& c) {
    if (empty()) {
      min_col = max_col = c.col;
      min_row = max_row = c.row;
      return;
    }
    min_col = std::min(min_col, c.col);
    max_col = std::max(max_col, c.col);
    min_row = std::min(min_row, c.row);
    max_row = std::max(max_row, c.row);
  }
  // Cells of the window over the bounds plus `margin` on each side (0 when empty).
  int64_t window_cells(int margin = 0) const;
};

class CellStore {
 public:
  virtual ~CellStore() = default;
  // nullptr when the cell was never written.
  virtual const MapCell* find(const Cell& c) const = 0;
  // Creates the cell; nullptr when the store cannot hold it (outside a dense window).
  virtual MapCell* get(const Cell& c) = 0;
  // Cells (col_lo, row) .. (col_hi, row) into out[0 .. col_hi - col_lo], as find() and get() give
  // each: neighbourhood walks look a row up at once.
  virtual void find_row(int row, int col_lo, int col_hi, const MapCell** out) const;
  virtual void get_row(int row, int col_lo, int col_hi, MapCell** out);
  // Every cell that may have been written (a sparse store also visits the rest of its blocks).
  virtual void for_each(const std::function<void(const Cell&, const MapCell&)>& f) const = 0;
  // Cells ever written.
  const CellBounds& bounds() const { return bounds_; }
  virtual size_t memory_bytes() const = 0;
  virtual std::unique_ptr<CellStore> clone() const = 0;

 protected:
  CellBounds bounds_;
};

class SparseCellStore : public CellStore {
 public:
  explicit SparseCellStore(int block_cells);
  const MapCell* find(const Cell& c) const override;
  MapCell* get(const Cell& c) override;
  // A block's row at a time.
  void find_row(int row, int col_lo, int col_hi, const MapCell** out) const override;
  void get_row(int row, int col_lo, int col_hi, MapCell** out) override;
  void for_each(const std::function<void(const Cell&, const MapCell&)>& f) const override;
  size_t memory_bytes() const override;
  std::unique_ptr<CellStore> clone() const override;
  size_t block_count() const { return blocks_.size(); }
  // The key of block (bx, by), the block of cells [bx * block_cells, (bx + 1) * block_cells) x ...
  static int64_t block_key(int bx, int by);
  // The block column (or row) of a cell column (or row).
  static int block_of(int cell, int block_cells);
  // Bytes each block takes (its cells, its record and its hash node).
  static size_t block_bytes(int block_cells);

 private:
  struct Block {
    std::vector<MapCell> cells;
  };
  int64_t key_of(const Cell& c, int& local) const;
  // The cell in the last block looked up, when it holds c: no division, no hash.
  MapCell* in_last_block(const Cell& c) const {
    const auto col = static_cast<unsigned>(c.col - last_first_.col);
    const auto row = static_cast<unsigned>(c.row - last_first_.row);
    const auto n = static_cast<unsigned>(block_cells_);
    if (last_block_ == nullptr || col >= n || row >= n) return nullptr;
    return &last_block_->cells[row * n + col];
  }
  void remember(int64_t key, Block* block) const;
  // Of the cells from (col, row) on along the row, how many lie in its block (at most `want`).
  int in_block_from(int col, int want) const;
  int block_cells_;
  std::unordered_map<int64_t, std::unique_ptr<Block>> blocks_;
  // Scans walk along walls: most lookups hit the block of the one before.
  mutable Block* last_block_ = nullptr;
  mutable Cell last_first_{0, 0};  // the last block's first cell
};

class DenseCellStore : public CellStore {
 public:
  // Covers columns and rows [first, first + size).
  DenseCellStore(int first_col, int first_row, int size);
  const MapCell* find(const Cell& c) const override;
  MapCell* get(const Cell& c) override;
  void for_each(const std::function<void(const Cell&, const MapCell&)>& f) const override;
  size_t memory_bytes() const override { return cells_.size() * sizeof(MapCell) + touched_.size(); }
  std::unique_ptr<CellStore> clone() const override {
    return std::make_unique<DenseCellStore>(*this);
  }

 private:
  bool inside(const Cell& c) const {
    return c.col >= first_col_ && c.row >= first_row_ && c.col < first_col_ + size_ &&
           c.row < first_row_ + size_;
  }
  size_t index(const Cell& c) const {
    return static_cast<size_t>(c.row - first_row_) * static_cast<size_t>(size_) +
           static_cast<size_t>(c.col - first_col_);
  }
  int first_col_, first_row_, size_;
  std::vector<MapCell> cells_;
  std::vector<uint8_t> touched_;
};

}  // namespace slamnav::mapper
