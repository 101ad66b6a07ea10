#pragma once
// What drawing scans into a ScanMap allocates, counted without drawing them: the 1 m blocks of
// a sparse store that ScanMap::integrate writes into (the robot's body, every beam's cells with
// ray clearing, every beam's end and the nearest-point reach around it) and the reference
// points. An upper bound a few per cent above the drawing's own: a beam counts every block its
// line crosses, where the drawing's Bresenham line may cut a block's corner, and every end
// counts its reach, where the drawing gives one only to a cell's first. A resume
// counts a saved graph's cost so before it draws anything.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "scan_map.hpp"

namespace slamnav::mapper {

class DrawingTally {
 public:
  // Counting stops at `max_blocks` (a hostile file's blocks are not all held to be refused).
  explicit DrawingTally(const MapConfig& how, size_t max_blocks = SIZE_MAX);
  // A scan drawn as draw_scan draws it: `points` and `sensor` in the robot frame at `pose`.
  void add(const Pose2& pose, const Eigen::Vector2d& sensor,
           const std::vector<Eigen::Vector2d>& points);
  size_t blocks() const { return blocks_.size(); }
  bool full() const { return blocks_.size() >= max_blocks_; }
  // Bytes of the drawn map's cells and reference points (a dense store's cells are fixed).
  double bytes() const;

 private:
  // The blocks holding a cell whose centre lies within `reach_cells` cells (at most) and
  // `radius` m of `centre`, as the drawing's nearest-point reach and robot body write them.
  void add_disk(const Eigen::Vector2d& centre, int reach_cells, double radius);
  void count(int bx, int by);
  void add_beam(const Cell& from, const Cell& to);
  int block_of(int cell) const;

  MapConfig how_;
  ScanMap geometry_;  // a sparse map with nothing in it: cell_of as the drawing's
  int block_cells_;
  int nearest_reach_cells_;
  size_t max_blocks_;
  std::unordered_set<int64_t> blocks_;
  size_t points_ = 0;
};

}  // namespace slamnav::mapper
