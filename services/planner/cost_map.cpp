#include "cost_map.hpp"

#include <algorithm>
#include <stdexcept>

namespace slamnav::planner {
CostMap::CostMap(int size) : size_(size), half_((size + 1) / 2) {
  if (size < 3 || size % 2 == 0)
    throw std::invalid_argument("cost matrix size must be odd and >= 3");
}

void CostMap::compute(const OccupancyMap& map) {
  width_ = static_cast<size_t>(map.geometry().width());
  height_ = static_cast<size_t>(map.geometry().height());
  cost_.assign(width_ * height_, 0);
  stamp(map, 0, 0, static_cast<int>(width_) - 1, static_cast<int>(height_) - 1);
}

void CostMap::update(const OccupancyMap& map, int col0, int row0, int col1, int row1) {
  if (static_cast<size_t>(map.geometry().width()) != width_ ||
      static_cast<size_t>(map.geometry().height()) != height_) {
    return compute(map);
  }
  const int reach = half_ - 1;  // blocked cells farther than this add nothing
  const int w = static_cast<int>(width_), h = static_cast<int>(height_);
  const int c0 = std::max(0, col0 - reach), c1 = std::min(w - 1, col1 + reach);
  const int r0 = std::max(0, row0 - reach), r1 = std::min(h - 1, row1 + reach);
  for (int r = r0; r <= r1; ++r)
    std::fill_n(&cost_[static_cast<size_t>(r) * width_ + static_cast<size_t>(c0)], c1 - c0 + 1, 0);
  stamp(map, c0, r0, c1, r1);
}

// Writes the cost of cells in [c0, c1] x [r0, r1] (already zero). A free cell's nearest blocked
// cell is always on the boundary of a blocked region, so only boundary cells stamp their window:
// a few per metre of wall instead of every padded cell.
void CostMap::stamp(const OccupancyMap& map, int c0, int r0, int c1, int r1) {
  const int reach = half_ - 1;
  const int w = static_cast<int>(width_), h = static_cast<int>(height_);
  const auto blocked = [&](int c, int r) {
    return c >= 0 && r >= 0 && c < w && r < h && map.at({c, r}) == kCellOccupied;
  };
  const auto peak_cost = static_cast<uint16_t>(half_ * half_);
  for (int r = std::max(0, r0 - reach); r <= std::min(h - 1, r1 + reach); ++r) {
    for (int c = std::max(0, c0 - reach); c <= std::min(w - 1, c1 + reach); ++c) {
      if (!blocked(c, r)) continue;
      const bool inside = c >= c0 && c <= c1 && r >= r0 && r <= r1;
      if (inside) cost_[static_cast<size_t>(r) * width_ + static_cast<size_t>(c)] = peak_cost;
      const bool boundary =
          !blocked(c - 1, r) || !blocked(c + 1, r) || !blocked(c, r - 1) || !blocked(c, r + 1);
      if (!boundary) continue;
      for (int dr = -reach; dr <= reach; ++dr) {
        const int rr = r + dr;
        if (rr < r0 || rr > r1) continue;
        for (int dc = -reach; dc <= reach; ++dc) {
          const int cc = c + dc;
          if (cc < c0 || cc > c1) continue;
          uint16_t& v = cost_[static_cast<size_t>(rr) * width_ + static_cast<size_t>(cc)];
          const int value = half_ * half_ - (dr * dr + dc * dc);
          if (value > v) v = static_cast<uint16_t>(value);
        }
      }
    }
  }
}

}  // namespace slamnav::planner
