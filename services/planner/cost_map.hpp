#pragma once
// The obstacle cost matrix (thesis 3.7.2, Figure 3.6): around every blocked cell of the
// pathing map, value ceil(N/2)^2 - d^2 within the N x N window (d in cells), combined by
// maximum (values below zero are 0). Only blocked cells on a region's boundary need to stamp
// their window (an interior cell is never the nearest to a free cell), so the cost is linear in
// the cells plus N^2 per metre of boundary. After a map change only the changed region (plus
// the window) is recomputed.
#include <cstdint>
#include <vector>

#include "slamnav/common/occupancy_map.hpp"

namespace slamnav::planner {

class CostMap {
 public:
  explicit CostMap(int size = 7);
  // Recomputes every cell of `map` (blocked = kCellOccupied).
  void compute(const OccupancyMap& map);
  // `map` has the same geometry as the last one; only cells in [col0, col1] x [row0, row1]
  // changed. Falls back to compute() when the geometry differs.
  void update(const OccupancyMap& map, int col0, int row0, int col1, int row1);

  int size() const { return size_; }
  int peak() const { return half_ * half_; }  // the value on a blocked cell
  uint16_t at(int col, int row) const {
    return cost_[static_cast<size_t>(row) * width_ + static_cast<size_t>(col)];
  }
  int width() const { return static_cast<int>(width_); }
  int height() const { return static_cast<int>(height_); }

 private:
  int size_, half_;
  size_t width_ = 0, height_ = 0;
  void stamp(const OccupancyMap& map, int c0, int r0, int c1, int r1);
  std::vector<uint16_t> cost_;
};

}  // namespace slamnav::planner
