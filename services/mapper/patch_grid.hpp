#pragma once
// GMapping's map, one per particle: each cell counts the beams that ended in it (hits) and that
// reached it (visits), and keeps the mean of the beam ends (Grisetti 2007, section IV). Cells
// live in 16 x 16 patches, patches in 16 x 16 chunks, both shared between particles
// copy-on-write: copying a grid (a resample) copies chunk pointers, and a particle copies a
// chunk or a patch only when it first writes into one that another particle still holds.
// Cell (col, row) covers [col*res, (col+1)*res) x [row*res, ...).
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "slamnav/common/grid2.hpp"

namespace slamnav::mapper {

struct HitCell {
  // Counts saturate by halving both (keeping their ratio, all the matcher asks of them); four
  // bytes a cell keep 30 particles' maps within tens of MB.
  uint8_t hits = 0;
  uint8_t visits = 0;
  // The mean beam end, from the cell's centre, in 1/256 of a cell (0.2 mm at 5 cm).
  int8_t mean_x = 0, mean_y = 0;
  // Share of visits that ended here; -1 when never visited (GMapping's unknown).
  double occupancy() const {
    return visits == 0 ? -1.0 : static_cast<double>(hits) / static_cast<double>(visits);
  }
};

// occupancy() > share and occupancy() < share for one share, by a table over the visit counts:
// the matcher's inner loop asks it of every cell around every beam end.
class ShareTest {
 public:
  explicit ShareTest(double share) {
    for (int v = 0; v <= UINT8_MAX; ++v) {
      int h = 0;
      while (h <= UINT8_MAX && !(h > share * v)) ++h;
      occupied_from_[static_cast<size_t>(v)] = static_cast<uint16_t>(v == 0 ? UINT8_MAX + 1 : h);
      h = 0;
      while (h <= UINT8_MAX && h < share * v) ++h;
      free_below_[static_cast<size_t>(v)] = static_cast<uint16_t>(h);
    }
  }
  bool occupied(const HitCell& c) const { return c.hits >= occupied_from_[c.visits]; }
  bool free(const HitCell& c) const { return c.hits < free_below_[c.visits]; }

 private:
  std::array<uint16_t, UINT8_MAX + 1> occupied_from_{};  // fewest hits that are occupied
  std::array<uint16_t, UINT8_MAX + 1> free_below_{};     // fewest hits that are not free
};

class PatchGrid {
 public:
  static constexpr int kPatchBits = 4;  // 16 x 16 cells per patch
  static constexpr int kPatchCells = 1 << kPatchBits;
  static constexpr int kChunkBits = 4;  // 16 x 16 patches per chunk of the directory
  static constexpr int kChunkPatches = 1 << kChunkBits;

 private:
  struct Patch {
    std::array<HitCell, kPatchCells * kPatchCells> cells;  // row by row
    // Bit col of row `row`: whether cells[row * kPatchCells + col] is occupied by the grid's
    // share, and whether it was visited and is not free (it hides an occupied cell behind it).
    // Kept with every count, so a kernel finds its map points by a few bit operations rather
    // than two share tests a cell.
    std::array<uint16_t, kPatchCells> occupied_rows{};
    std::array<uint16_t, kPatchCells> not_free_rows{};
  };
  static_assert(kPatchCells <= 16, "a patch row's occupancy is 16 bits");

 public:
  // A directory this large is not grown further, so a pose gone astray (an odometry jump of
  // kilometres) cannot take the memory: 4096 chunks of 256 x 256 cells, 819 m square at 5 cm.
  static constexpr long kMaxChunks = 4096;

  // occupied_share: a cell is occupied when more than this share of its visits ended in it.
  PatchGrid(double resolution, double occupied_share);

  double resolution() const { return resolution_; }
  const ShareTest& share() const { return share_; }
  // Clamped to +-2^29 cells (ScanMap's clamp), NaN to the far end.
  Cell cell_of(const Eigen::Vector2d& p) const { return {to_cell(p.x()), to_cell(p.y())}; }
  Eigen::Vector2d center_of(const Cell& c) const {
    return {(c.col + 0.5) * resolution_, (c.row + 0.5) * resolution_};
  }
  // nullptr when the cell's patch was never written. Inline: the matcher's inner loop.
  const HitCell* find(const Cell& c) const {
    const Patch* patch = patch_of(c);
    return patch ? &patch->cells[cell_slot(c)] : nullptr;
  }
  // find() that remembers the last patch it looked in: a beam's kernel mostly lies in one.
  class Reader {
   public:
    explicit Reader(const PatchGrid& grid) : grid_(grid) {}
    const HitCell* find(const Cell& c) {
      const int pc = c.col >> kPatchBits, pr = c.row >> kPatchBits;
      if (pc != patch_col_ || pr != patch_row_) {
        patch_col_ = pc;
        patch_row_ = pr;
        patch_ = grid_.patch_of(c);
      }
      return patch_ ? &patch_->cells[cell_slot(c)] : nullptr;
    }
    // Bit i: whether cell (col0 + i, row) is occupied, for i < width <= 32 (no cell of a patch
    // never written is).
    uint32_t occupied_bits(int row, int col0, int width) {
      return bits(&Patch::occupied_rows, row, col0, width);
    }
    // Bit i: whether cell (col0 + i, row) was visited and is not free.
    uint32_t not_free_bits(int row, int col0, int width) {
      return bits(&Patch::not_free_rows, row, col0, width);
    }

   private:
    uint32_t bits(std::array<uint16_t, kPatchCells> Patch::*rows, int row, int col0, int width) {
      constexpr int kMask = kPatchCells - 1;
      const int in_col0 = col0 & kMask;
      if (in_col0 + width <= kPatchCells) {  // most runs lie in one patch
        find({col0, row});
        if (patch_ == nullptr) return 0;
        return ((patch_->*rows)[static_cast<size_t>(row & kMask)] >> in_col0) &
               ((1u << width) - 1u);
      }
      uint32_t out = 0;
      for (int col = col0; col < col0 + width;) {
        const int in_col = col & kMask;
        const int n = std::min(kPatchCells - in_col, col0 + width - col);
        find({col, row});
        if (patch_ != nullptr) {
          const uint32_t run = (patch_->*rows)[static_cast<size_t>(row & kMask)] >> in_col;
          out |= (run & ((1u << n) - 1u)) << (col - col0);
        }
        col += n;
      }
      return out;
    }
    const PatchGrid& grid_;
    int patch_col_ = INT32_MIN, patch_row_ = INT32_MIN;
    const Patch* patch_ = nullptr;
  };
  // The mean beam end of a cell that was hit.
  Eigen::Vector2d mean_of(const Cell& c, const HitCell& cell) const {
    return center_of(c) + Eigen::Vector2d(cell.mean_x, cell.mean_y) * (resolution_ / 256.0);
  }

  // Whether the directory, grown to hold the cell, stays within kMaxChunks.
  bool can_hold(const Cell& c) const;
  // A beam reached the cell and went on. Both leave out a cell the grid cannot hold.
  void visit(const Cell& c);
  // A beam ended at `p`, in cell c.
  void hit(const Cell& c, const Eigen::Vector2d& p);
  // visit() and hit() that remember the last patch they made the grid's own: a beam's cells run
  // through few patches. Only while the grid is not copied (a copy would share that patch).
  class Writer {
   public:
    explicit Writer(PatchGrid& grid) : grid_(grid) {}
    void visit(const Cell& c) {
      if (HitCell* cell = writable(c)) {
        count_visit(*cell);
        grid_.mark_occupancy(*patch_, c, *cell);
      }
    }
    void hit(const Cell& c, const Eigen::Vector2d& p) {
      if (HitCell* cell = writable(c)) {
        grid_.count_hit(*cell, c, p);
        grid_.mark_occupancy(*patch_, c, *cell);
      }
    }

   private:
    HitCell* writable(const Cell& c) {
      const int pc = c.col >> kPatchBits, pr = c.row >> kPatchBits;
      if (patch_ == nullptr || pc != patch_col_ || pr != patch_row_) {
        patch_ = grid_.writable_patch(c);
        patch_col_ = pc;
        patch_row_ = pr;
      }
      return patch_ ? &patch_->cells[cell_slot(c)] : nullptr;
    }
    PatchGrid& grid_;
    int patch_col_ = 0, patch_row_ = 0;
    Patch* patch_ = nullptr;
  };

  // Bytes of what this grid holds, each chunk and patch divided by the grids sharing it (so the
  // sum over particles is what they all take), plus its directory.
  size_t shared_memory_bytes() const;
  size_t patch_count() const;

 private:
  // Chunks are shared copy-on-write too: a particle copies a chunk's patch pointers (4 kB) when
  // it first writes into it, not a directory of the whole map.
  struct Chunk {
    std::array<std::shared_ptr<Patch>, kChunkPatches * kChunkPatches> patches;
  };
  const Patch* patch_of(const Cell& c) const {
    const long slot = chunk_slot(c);
    if (slot < 0) return nullptr;
    const Chunk* chunk = chunks_[static_cast<size_t>(slot)].get();
    return chunk ? chunk->patches[patch_slot(c)].get() : nullptr;
  }
  // The cell's patch, in a chunk of this grid's own (created or copied if need be; the
  // directory grows to hold it); nullptr when it cannot hold it.
  Patch* writable_patch(const Cell& c);
  static void count_visit(HitCell& cell) {
    if (cell.visits == UINT8_MAX) {  // halving both keeps the share of hits
      cell.visits /= 2;
      cell.hits /= 2;
    }
    ++cell.visits;
  }
  void count_hit(HitCell& cell, const Cell& c, const Eigen::Vector2d& p) const;
  void mark_occupancy(Patch& patch, const Cell& c, const HitCell& cell) const {
    constexpr int kMask = kPatchCells - 1;
    const auto bit = static_cast<uint16_t>(1u << (c.col & kMask));
    const auto set = [bit](uint16_t& row, bool on) {
      row = static_cast<uint16_t>(on ? row | bit : row & ~bit);
    };
    const auto r = static_cast<size_t>(c.row & kMask);
    set(patch.occupied_rows[r], share_.occupied(cell));
    set(patch.not_free_rows[r], cell.visits > 0 && !share_.free(cell));
  }
  // The directory's chunks [col0, col1) x [row0, row1) once grown to hold a chunk.
  struct Extent {
    int col0, row0, col1, row1;
    long chunks() const { return static_cast<long>(col1 - col0) * (row1 - row0); }
  };
  Extent grown_to_hold(int chunk_col, int chunk_row) const;
  void grow_to(int chunk_col, int chunk_row);
  // Cells to patches and chunks by arithmetic shift: floor division, for negatives too
  // (defined since C++20, and by GCC and Clang before).
  long chunk_slot(const Cell& c) const {
    return slot_of(c.col >> (kPatchBits + kChunkBits), c.row >> (kPatchBits + kChunkBits));
  }
  long slot_of(int chunk_col, int chunk_row) const {
    const int i = chunk_col - first_col_, j = chunk_row - first_row_;
    if (i < 0 || j < 0 || i >= width_ || j >= height_) return -1;
    return static_cast<long>(j) * width_ + i;
  }
  static size_t patch_slot(const Cell& c) {
    constexpr int kMask = kChunkPatches - 1;
    return static_cast<size_t>(((c.row >> kPatchBits) & kMask) * kChunkPatches +
                               ((c.col >> kPatchBits) & kMask));
  }

 public:
  static size_t cell_slot(const Cell& c) {
    constexpr int kMask = kPatchCells - 1;
    return static_cast<size_t>((c.row & kMask) * kPatchCells + (c.col & kMask));
  }

 private:
  int to_cell(double v) const {
    constexpr int kFarthest = 1 << 29;
    const double c = v * inverse_resolution_;
    if (!(c > -kFarthest && c < kFarthest)) return c < 0.0 ? -kFarthest : kFarthest;  // NaN: far
    return floor_to_int(c);
  }

  double resolution_;
  double inverse_resolution_;
  ShareTest share_;
  // Chunks (first_col_ + i, first_row_ + j) at [j * width_ + i]; null where none.
  std::vector<std::shared_ptr<Chunk>> chunks_;
  int first_col_ = 0, first_row_ = 0, width_ = 0, height_ = 0;
};

}  // namespace slamnav::mapper
