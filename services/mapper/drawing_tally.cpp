#include "drawing_tally.hpp"

#include <algorithm>
#include <cmath>

#include "slamnav/common/grid2.hpp"

namespace slamnav::mapper {
namespace {

MapConfig sparse(MapConfig how) {
  how.storage = "sparse";
  return how;
}

}  // namespace

DrawingTally::DrawingTally(const MapConfig& how, size_t max_blocks)
    : how_(how),
      geometry_(sparse(how)),
      block_cells_(ScanMap::block_cells(how)),
      nearest_reach_cells_(ScanMap::nearest_reach_cells(how)),
      max_blocks_(max_blocks) {}

void DrawingTally::count(int bx, int by) {
  if (!full()) blocks_.insert(SparseCellStore::block_key(bx, by));
}

int DrawingTally::block_of(int cell) const {
  return SparseCellStore::block_of(cell, block_cells_);
}

void DrawingTally::add_disk(const Eigen::Vector2d& centre, int reach_cells, double radius) {
  const Cell at = geometry_.cell_of(centre);
  const Cell lo{at.col - reach_cells, at.row - reach_cells};
  const Cell hi{at.col + reach_cells, at.row + reach_cells};
  // Of a block's cells within lo .. hi, the one nearest `at` along an axis has the centre
  // nearest `centre` along it.
  const auto nearest = [&](int block, int own, int low, int high) {
    return std::clamp(own, std::max(low, block * block_cells_),
                      std::min(high, (block + 1) * block_cells_ - 1));
  };
  const double radius2 = radius * radius;
  for (int by = block_of(lo.row); by <= block_of(hi.row); ++by) {
    for (int bx = block_of(lo.col); bx <= block_of(hi.col); ++bx) {
      const Cell c{nearest(bx, at.col, lo.col, hi.col), nearest(by, at.row, lo.row, hi.row)};
      if ((geometry_.center_of(c) - centre).squaredNorm() <= radius2) count(bx, by);
    }
  }
}

// Every cell of the drawing's line holds a point of the line between the two cells' centres,
// so the blocks that line crosses hold every cell it clears.
void DrawingTally::add_beam(const Cell& from, const Cell& to) {
  const auto in_blocks = [&](const Cell& c) {
    return Eigen::Vector2d((c.col + 0.5) / block_cells_, (c.row + 0.5) / block_cells_);
  };
  const auto counted = [&](const Cell& block) {
    count(block.col, block.row);
    return !full();
  };
  walk_cells_crossed(
      in_blocks(from), in_blocks(to), [&](const Cell& block, double) { return counted(block); },
      [&](const Cell& a, const Cell& b) { return counted(a) && counted(b); });
}

void DrawingTally::add(const Pose2& pose, const Eigen::Vector2d& sensor,
                       const std::vector<Eigen::Vector2d>& points) {
  const Eigen::Vector2d origin_m = pose.transform(sensor);
  const Cell origin = geometry_.cell_of(origin_m);
  if (ScanMap::beyond_any_map(origin)) return;
  if (how_.traversed_radius > 0.0) {
    const int body_cells = static_cast<int>(std::ceil(how_.traversed_radius / how_.resolution)) + 1;
    add_disk(origin_m, body_cells, how_.traversed_radius);
  }
  for (const auto& p : points) {
    if (full()) return;
    const Eigen::Vector2d end_m = pose.transform(p);
    const Cell end = geometry_.cell_of(end_m);
    if (ScanMap::beyond_any_map(end)) continue;
    ++points_;
    if (how_.ray_clearing) add_beam(origin, end);
    count(block_of(end.col), block_of(end.row));
    add_disk(end_m, nearest_reach_cells_, how_.nearest_radius);
  }
}

double DrawingTally::bytes() const {
  const double references = static_cast<double>(points_) * sizeof(ReferencePoint);
  if (how_.storage == "dense") {
    const double side = std::ceil(how_.dense_size / how_.resolution);
    return side * side * sizeof(MapCell) + references;
  }
  return static_cast<double>(blocks_.size()) *
             static_cast<double>(SparseCellStore::block_bytes(block_cells_)) +
         references;
}

}  // namespace slamnav::mapper
