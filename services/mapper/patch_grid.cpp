#include "patch_grid.hpp"

#include <algorithm>
#include <cmath>

namespace slamnav::mapper {
namespace {

int16_t to_offset(double cells) {
  return static_cast<int16_t>(std::clamp(std::lround(cells * 65536.0), -32767L, 32767L));
}

void count_visit(HitCell& cell) {
  if (cell.visits == UINT16_MAX) {  // halving both keeps the share of hits
    cell.visits /= 2;
    cell.hits /= 2;
  }
  ++cell.visits;
}

}  // namespace

PatchGrid::PatchGrid(double resolution)
    : resolution_(resolution), inverse_resolution_(1.0 / resolution) {}

void PatchGrid::grow_to(int patch_col, int patch_row) {
  // Room for some more patches on the side it grows, so a robot driving on does not regrow it
  // at every patch.
  constexpr int kMargin = 8;
  int col0 = first_col_, row0 = first_row_, col1 = first_col_ + width_, row1 = first_row_ + height_;
  if (width_ == 0) {
    col0 = col1 = patch_col;
    row0 = row1 = patch_row;
  }
  if (patch_col < col0) col0 = patch_col - kMargin;
  if (patch_row < row0) row0 = patch_row - kMargin;
  if (patch_col >= col1) col1 = patch_col + 1 + kMargin;
  if (patch_row >= row1) row1 = patch_row + 1 + kMargin;
  std::vector<std::shared_ptr<Patch>> grown(static_cast<size_t>(col1 - col0) *
                                            static_cast<size_t>(row1 - row0));
  for (int j = 0; j < height_; ++j) {
    for (int i = 0; i < width_; ++i) {
      const size_t to = static_cast<size_t>(first_row_ + j - row0) *
                            static_cast<size_t>(col1 - col0) +
                        static_cast<size_t>(first_col_ + i - col0);
      grown[to] = std::move(patches_[static_cast<size_t>(j) * width_ + i]);
    }
  }
  patches_ = std::move(grown);
  first_col_ = col0;
  first_row_ = row0;
  width_ = col1 - col0;
  height_ = row1 - row0;
}

HitCell& PatchGrid::writable(const Cell& c) {
  const int pc = c.col >> kPatchBits, pr = c.row >> kPatchBits;
  long slot = slot_of(pc, pr);
  if (slot < 0) {
    grow_to(pc, pr);
    slot = slot_of(pc, pr);
  }
  auto& patch = patches_[static_cast<size_t>(slot)];
  // use_count only falls while others let go: 1 means no other grid holds it.
  if (!patch) {
    patch = std::make_shared<Patch>();
  } else if (patch.use_count() > 1) {
    patch = std::make_shared<Patch>(*patch);
  }
  return patch->cells[cell_slot(c)];
}

void PatchGrid::visit(const Cell& c) {
  count_visit(writable(c));
}

void PatchGrid::hit(const Cell& c, const Eigen::Vector2d& p) {
  HitCell& cell = writable(c);
  count_visit(cell);
  ++cell.hits;
  const Eigen::Vector2d offset = (p - center_of(c)) / resolution_;
  const double n = cell.hits;
  cell.mean_x = to_offset(cell.mean_x / 65536.0 + (offset.x() - cell.mean_x / 65536.0) / n);
  cell.mean_y = to_offset(cell.mean_y / 65536.0 + (offset.y() - cell.mean_y / 65536.0) / n);
}

size_t PatchGrid::shared_memory_bytes() const {
  double bytes = static_cast<double>(patches_.capacity() * sizeof(patches_[0]));
  for (const auto& p : patches_) {
    if (p) bytes += static_cast<double>(sizeof(Patch)) / static_cast<double>(p.use_count());
  }
  return static_cast<size_t>(bytes);
}

size_t PatchGrid::patch_count() const {
  return static_cast<size_t>(
      std::count_if(patches_.begin(), patches_.end(), [](const auto& p) { return p != nullptr; }));
}

}  // namespace slamnav::mapper
