#pragma once
// The obstacle cost matrix (thesis 3.7.2, Figure 3.6): around every blocked cell of the
// pathing map, value ceil(N/2)^2 - d^2 within the N x N window (d in cells), combined by
// maximum. Since the maximum belongs to the nearest blocked cell, and any blocked cell outside
// the window is at least ceil(N/2) away, the value is max(0, c^2 - d_min^2) with d_min from an
// exact Euclidean distance transform: linear in the cells. After a map change only the changed
// region (plus the window) is recomputed.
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
  uint16_t at(int col, int row) const { return cost_[static_cast<size_t>(row) * width_ + static_cast<size_t>(col)]; }
  int width() const { return static_cast<int>(width_); }
  int height() const { return static_cast<int>(height_); }

 private:
  int size_, half_;
  size_t width_ = 0, height_ = 0;
  std::vector<uint16_t> cost_;
};

// Squared Euclidean distance (cells^2) from every cell to the nearest cell where `blocked` is
// true (Felzenszwalb & Huttenlocher 2012); `cap` where there is none.
std::vector<int32_t> squared_distance_transform(const std::vector<uint8_t>& blocked, int width, int height, int32_t cap);

}  // namespace slamnav::planner
