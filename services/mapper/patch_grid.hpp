#pragma once
// GMapping's map, one per particle: each cell counts the beams that ended in it (hits) and that
// reached it (visits), and keeps the mean of the beam ends (Grisetti 2007, section IV). Cells
// live in 16 x 16 patches shared between particles copy-on-write: copying a grid (a resample)
// copies patch pointers, and a particle copies a patch only when it first writes into one that
// another particle still holds. Cell (col, row) covers [col*res, (col+1)*res) x [row*res, ...).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "slamnav/common/grid2.hpp"

namespace slamnav::mapper {

struct HitCell {
  uint16_t hits = 0;
  uint16_t visits = 0;
  // The mean beam end, from the cell's centre, in 1/65536 of a cell.
  int16_t mean_x = 0, mean_y = 0;
  // Share of visits that ended here; -1 when never visited (GMapping's unknown).
  double occupancy() const {
    return visits == 0 ? -1.0 : static_cast<double>(hits) / static_cast<double>(visits);
  }
  // occupancy() > share, and occupancy() < share, without dividing (the matcher's inner loop).
  bool occupied(double share) const { return visits > 0 && hits > share * visits; }
  bool free(double share) const { return hits < share * visits; }
};

class PatchGrid {
 public:
  static constexpr int kPatchBits = 4;
  static constexpr int kPatchCells = 1 << kPatchBits;

  explicit PatchGrid(double resolution);

  double resolution() const { return resolution_; }
  // Clamped to +-2^29 cells (ScanMap's clamp), NaN to the far end.
  Cell cell_of(const Eigen::Vector2d& p) const {
    return {to_cell(p.x()), to_cell(p.y())};
  }
  Eigen::Vector2d center_of(const Cell& c) const {
    return {(c.col + 0.5) * resolution_, (c.row + 0.5) * resolution_};
  }
  // nullptr when the cell's patch was never written. Inline: the matcher's inner loop.
  const HitCell* find(const Cell& c) const {
    const long slot = slot_of(c.col >> kPatchBits, c.row >> kPatchBits);
    if (slot < 0) return nullptr;
    const Patch* patch = patches_[static_cast<size_t>(slot)].get();
    return patch ? &patch->cells[cell_slot(c)] : nullptr;
  }
  // The mean beam end of a cell that was hit.
  Eigen::Vector2d mean_of(const Cell& c, const HitCell& cell) const {
    return center_of(c) + Eigen::Vector2d(cell.mean_x, cell.mean_y) * (resolution_ / 65536.0);
  }

  // A beam reached the cell and went on.
  void visit(const Cell& c);
  // A beam ended at `p`, in cell c.
  void hit(const Cell& c, const Eigen::Vector2d& p);

  // Bytes of the patches this grid holds, each divided by the grids sharing it (so the sum
  // over particles is what they all take), plus its patch directory.
  size_t shared_memory_bytes() const;
  size_t patch_count() const;

 private:
  struct Patch {
    std::array<HitCell, kPatchCells * kPatchCells> cells;
  };
  // The patch of cell c, unshared and created if need be (the directory grows to hold it).
  HitCell& writable(const Cell& c);
  void grow_to(int patch_col, int patch_row);
  // Cells to patches by arithmetic shift: floor division, for negatives too (defined since
  // C++20, and by GCC and Clang before).
  long slot_of(int patch_col, int patch_row) const {
    const int i = patch_col - first_col_, j = patch_row - first_row_;
    if (i < 0 || j < 0 || i >= width_ || j >= height_) return -1;
    return static_cast<long>(j) * width_ + i;
  }
  static size_t cell_slot(const Cell& c) {
    constexpr int kMask = kPatchCells - 1;
    return static_cast<size_t>((c.row & kMask) * kPatchCells + (c.col & kMask));
  }
  int to_cell(double v) const {
    constexpr double kFarthest = 1 << 29;
    const double c = std::floor(v * inverse_resolution_);
    return static_cast<int>(c >= -kFarthest ? (c <= kFarthest ? c : kFarthest)
                                            : (c < -kFarthest ? -kFarthest : kFarthest));
  }

  double resolution_;
  double inverse_resolution_;
  // Patches (first_col_ + i, first_row_ + j) at [j * width_ + i]; null where none.
  std::vector<std::shared_ptr<Patch>> patches_;
  int first_col_ = 0, first_row_ = 0, width_ = 0, height_ = 0;
};

}  // namespace slamnav::mapper
