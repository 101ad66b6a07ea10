#pragma once
// Hector's map: a dense occupancy grid in log-odds that grows to hold what is drawn into it,
// read by bilinear interpolation with its gradient (Kohlbrecher et al. 2011, eqs. 4-6).
// Each cell's value is sampled at the cell's centre; unknown cells read 0.5.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "slamnav/common/grid2.hpp"

namespace slamnav::mapper {

struct LogOddsUpdate {
  float free = -0.405f;     // added to each cell a beam passes
  float occupied = 2.197f;  // added to the cell a beam ends in
  float limit = 8.0f;       // |log-odds| stays within this
  // A beam passes no cell within max(end_margin, end_margin_fraction * range) of its end: a
  // noisy range may end short of the surface as well as beyond it.
  double end_margin = 0.0;           // m
  double end_margin_fraction = 0.0;  // of the beam's range
};

class LogOddsGrid {
 public:
  // A grid this large (cells) is not grown further: a pose gone astray cannot take the memory.
  static constexpr size_t kMaxCells = 25'000'000;

  explicit LogOddsGrid(double resolution);

  double resolution() const { return resolution_; }
  bool empty() const { return cells_.empty(); }
  // Where the cells lie; meaningful once something was drawn.
  const GridGeometry& geometry() const { return geometry_; }

  struct Sample {
    double value = 0.0;                                  // occupancy probability M
    Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  // dM/dx, dM/dy per metre
  };
  // Eq. 4-6: M and its gradient at the world point `p`; outside the grid value 0, gradient 0.
  Sample sample(const Eigen::Vector2d& p) const;

  // One scan: free along each beam from `sensor` (world) to its end, occupied at the end, each
  // cell changed at most once (an end wins over a pass). False when the scan would make the
  // grid larger than kMaxCells; it is then not drawn.
  bool draw(const Eigen::Vector2d& sensor, const std::vector<Eigen::Vector2d>& ends,
            const LogOddsUpdate& update);

  // Occupancy probability of a cell (0.5 when unknown or outside).
  double probability(const Cell& cell) const;
  size_t memory_bytes() const { return cells_.capacity() * sizeof(GridCell); }

 private:
  static double passed_within2(const Eigen::Vector2d& sensor, const Eigen::Vector2d& end,
                               const LogOddsUpdate& update);
  struct GridCell {
    float log_odds = 0.0f;
    float probability = 0.5f;  // of log_odds, kept for the matcher's inner loop
    uint32_t mark = 0;         // the last scan's mark that changed it
  };
  // Grows the grid (with a margin) to hold the box; false beyond kMaxCells.
  bool cover(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);
  void add(GridCell& cell, float log_odds, float limit);

  double resolution_;
  GridGeometry geometry_;
  std::vector<GridCell> cells_;
  uint32_t scan_mark_ = 0;  // free marks are even, end marks the odd one after
};

}  // namespace slamnav::mapper
