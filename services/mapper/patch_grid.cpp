#include "patch_grid.hpp"

#include <algorithm>
#include <cmath>

namespace slamnav::mapper {
namespace {

int8_t to_offset(double cells) {
  return static_cast<int8_t>(std::clamp(std::lround(cells * 256.0), -127L, 127L));
}

}  // namespace

PatchGrid::PatchGrid(double resolution, double occupied_share)
    : resolution_(resolution), inverse_resolution_(1.0 / resolution), share_(occupied_share) {}

PatchGrid::Extent PatchGrid::grown_to_hold(int chunk_col, int chunk_row) const {
  // Room for a few more chunks on the side it grows, so a robot driving on does not regrow it
  // at every chunk.
  constexpr int kMargin = 2;
  Extent e{first_col_, first_row_, first_col_ + width_, first_row_ + height_};
  if (width_ == 0) e = {chunk_col, chunk_row, chunk_col, chunk_row};
  if (chunk_col < e.col0) e.col0 = chunk_col - kMargin;
  if (chunk_row < e.row0) e.row0 = chunk_row - kMargin;
  if (chunk_col >= e.col1) e.col1 = chunk_col + 1 + kMargin;
  if (chunk_row >= e.row1) e.row1 = chunk_row + 1 + kMargin;
  return e;
}

bool PatchGrid::can_hold(const Cell& c) const {
  if (chunk_slot(c) >= 0) return true;
  constexpr int kShift = kPatchBits + kChunkBits;
  return grown_to_hold(c.col >> kShift, c.row >> kShift).chunks() <= kMaxChunks;
}

void PatchGrid::grow_to(int chunk_col, int chunk_row) {
  const Extent e = grown_to_hold(chunk_col, chunk_row);
  std::vector<std::shared_ptr<Chunk>> grown(static_cast<size_t>(e.chunks()));
  for (int j = 0; j < height_; ++j) {
    for (int i = 0; i < width_; ++i) {
      const size_t to =
          static_cast<size_t>(first_row_ + j - e.row0) * static_cast<size_t>(e.col1 - e.col0) +
          static_cast<size_t>(first_col_ + i - e.col0);
      grown[to] = std::move(chunks_[static_cast<size_t>(j) * width_ + i]);
    }
  }
  chunks_ = std::move(grown);
  first_col_ = e.col0;
  first_row_ = e.row0;
  width_ = e.col1 - e.col0;
  height_ = e.row1 - e.row0;
}

namespace {

// Makes `p` this holder's own: new when null, a copy when another holder shares it. use_count
// only falls while others let go (the particles' threads), so 1 means no one else holds it.
template <class T>
T& own(std::shared_ptr<T>& p) {
  if (!p) {
    p = std::make_shared<T>();
  } else if (p.use_count() > 1) {
    p = std::make_shared<T>(*p);
  }
  return *p;
}

}  // namespace

PatchGrid::Patch* PatchGrid::writable_patch(const Cell& c) {
  long slot = chunk_slot(c);
  if (slot < 0) {
    if (!can_hold(c)) return nullptr;
    grow_to(c.col >> (kPatchBits + kChunkBits), c.row >> (kPatchBits + kChunkBits));
    slot = chunk_slot(c);
  }
  Chunk& chunk = own(chunks_[static_cast<size_t>(slot)]);
  return &own(chunk.patches[patch_slot(c)]);
}

void PatchGrid::visit(const Cell& c) {
  Writer(*this).visit(c);
}

void PatchGrid::hit(const Cell& c, const Eigen::Vector2d& p) {
  Writer(*this).hit(c, p);
}

void PatchGrid::count_hit(HitCell& cell, const Cell& c, const Eigen::Vector2d& p) const {
  count_visit(cell);
  ++cell.hits;
  const Eigen::Vector2d offset = (p - center_of(c)) / resolution_;
  const double n = cell.hits;
  cell.mean_x = to_offset(cell.mean_x / 256.0 + (offset.x() - cell.mean_x / 256.0) / n);
  cell.mean_y = to_offset(cell.mean_y / 256.0 + (offset.y() - cell.mean_y / 256.0) / n);
}

size_t PatchGrid::shared_memory_bytes() const {
  double bytes = static_cast<double>(chunks_.capacity() * sizeof(chunks_[0]));
  for (const auto& chunk : chunks_) {
    if (!chunk) continue;
    double held = sizeof(Chunk);
    for (const auto& p : chunk->patches) {
      if (p) held += static_cast<double>(sizeof(Patch)) / static_cast<double>(p.use_count());
    }
    bytes += held / static_cast<double>(chunk.use_count());
  }
  return static_cast<size_t>(bytes);
}

size_t PatchGrid::patch_count() const {
  size_t n = 0;
  for (const auto& chunk : chunks_) {
    if (!chunk) continue;
    n += static_cast<size_t>(std::count_if(chunk->patches.begin(), chunk->patches.end(),
                                           [](const auto& p) { return p != nullptr; }));
  }
  return n;
}

}  // namespace slamnav::mapper
