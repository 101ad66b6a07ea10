#include "cell_store.hpp"

#include <algorithm>
#include <stdexcept>

namespace slamnav::mapper {
namespace {
int floor_div(int a, int b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}
}  // namespace

int64_t CellBounds::window_cells(int margin) const {
  if (empty()) return 0;
  const int64_t width = int64_t{max_col} - min_col + 1 + 2 * int64_t{margin};
  const int64_t height = int64_t{max_row} - min_row + 1 + 2 * int64_t{margin};
  return width * height;
}

void CellStore::find_row(int row, int col_lo, int col_hi, const MapCell** out) const {
  for (int col = col_lo; col <= col_hi; ++col) out[col - col_lo] = find({col, row});
}

void CellStore::get_row(int row, int col_lo, int col_hi, MapCell** out) {
  for (int col = col_lo; col <= col_hi; ++col) out[col - col_lo] = get({col, row});
}

SparseCellStore::SparseCellStore(int block_cells) : block_cells_(block_cells) {
  if (block_cells <= 0)
    throw std::invalid_argument("SparseCellStore: block size must be > 0 cells");
}

int64_t SparseCellStore::key_of(const Cell& c, int& local) const {
  const int bx = floor_div(c.col, block_cells_);
  const int by = floor_div(c.row, block_cells_);
  local = (c.row - by * block_cells_) * block_cells_ + (c.col - bx * block_cells_);
  return block_key(bx, by);
}

int SparseCellStore::block_of(int cell, int block_cells) {
  return floor_div(cell, block_cells);
}

int64_t SparseCellStore::block_key(int bx, int by) {
  // Shifted as unsigned: a negative block column shifted left is undefined behaviour in C++17.
  const uint64_t key = (uint64_t{static_cast<uint32_t>(bx)} << 32) | static_cast<uint32_t>(by);
  return static_cast<int64_t>(key);
}

size_t SparseCellStore::block_bytes(int block_cells) {
  return sizeof(Block) + static_cast<size_t>(block_cells * block_cells) * sizeof(MapCell) +
         32;  // + the hash node
}

void SparseCellStore::remember(int64_t key, Block* block) const {
  last_block_ = block;
  const auto bx = static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(key) >> 32));
  const auto by = static_cast<int32_t>(static_cast<uint32_t>(key & 0xffffffff));
  last_first_ = {bx * block_cells_, by * block_cells_};
}

const MapCell* SparseCellStore::find(const Cell& c) const {
  if (const MapCell* cell = in_last_block(c)) return cell;
  int local = 0;
  const int64_t key = key_of(c, local);
  const auto it = blocks_.find(key);
  if (it == blocks_.end()) return nullptr;
  remember(key, it->second.get());
  return &last_block_->cells[static_cast<size_t>(local)];
}

MapCell* SparseCellStore::get(const Cell& c) {
  bounds_.include(c);
  if (MapCell* cell = in_last_block(c)) return cell;
  int local = 0;
  const int64_t key = key_of(c, local);
  auto& block = blocks_[key];
  if (!block) {
    block = std::make_unique<Block>();
    block->cells.resize(static_cast<size_t>(block_cells_) * static_cast<size_t>(block_cells_));
  }
  remember(key, block.get());
  return &last_block_->cells[static_cast<size_t>(local)];
}

int SparseCellStore::in_block_from(int col, int want) const {
  return std::min(want, block_cells_ - (col - floor_div(col, block_cells_) * block_cells_));
}

void SparseCellStore::find_row(int row, int col_lo, int col_hi, const MapCell** out) const {
  for (int col = col_lo; col <= col_hi;) {
    const MapCell* first = find({col, row});
    const int n = in_block_from(col, col_hi - col + 1);
    for (int i = 0; i < n; ++i) out[col - col_lo + i] = first == nullptr ? nullptr : first + i;
    col += n;
  }
}

void SparseCellStore::get_row(int row, int col_lo, int col_hi, MapCell** out) {
  for (int col = col_lo; col <= col_hi;) {
    MapCell* first = get({col, row});
    const int n = in_block_from(col, col_hi - col + 1);
    for (int i = 0; i < n; ++i) out[col - col_lo + i] = first + i;
    col += n;
  }
  bounds_.include({col_hi, row});
}

void SparseCellStore::for_each(const std::function<void(const Cell&, const MapCell&)>& f) const {
  for (const auto& [key, block] : blocks_) {
    const int bx = static_cast<int>(key >> 32);
    const int by = static_cast<int>(static_cast<int32_t>(static_cast<uint32_t>(key & 0xffffffff)));
    for (int r = 0; r < block_cells_; ++r) {
      for (int col = 0; col < block_cells_; ++col) {
        f(Cell{bx * block_cells_ + col, by * block_cells_ + r},
          block->cells[static_cast<size_t>(r * block_cells_ + col)]);
      }
    }
  }
}

size_t SparseCellStore::memory_bytes() const {
  return blocks_.size() * block_bytes(block_cells_);
}

DenseCellStore::DenseCellStore(int first_col, int first_row, int size)
    : first_col_(first_col), first_row_(first_row), size_(size) {
  if (size <= 0) throw std::invalid_argument("DenseCellStore: size must be > 0 cells");
  cells_.resize(static_cast<size_t>(size) * static_cast<size_t>(size));
  touched_.assign(cells_.size(), 0);
}

const MapCell* DenseCellStore::find(const Cell& c) const {
  if (!inside(c)) return nullptr;
  const size_t i = index(c);
  return touched_[i] ? &cells_[i] : nullptr;
}

MapCell* DenseCellStore::get(const Cell& c) {
  if (!inside(c)) return nullptr;
  const size_t i = index(c);
  touched_[i] = 1;
  bounds_.include(c);
  return &cells_[i];
}

void DenseCellStore::for_each(const std::function<void(const Cell&, const MapCell&)>& f) const {
  for (size_t i = 0; i < cells_.size(); ++i) {
    if (!touched_[i]) continue;
    const int s = size_;
    f(Cell{first_col_ + static_cast<int>(i % static_cast<size_t>(s)),
           first_row_ + static_cast<int>(i / static_cast<size_t>(s))},
      cells_[i]);
  }
}

std::unique_ptr<CellStore> SparseCellStore::clone() const {
  auto copy = std::make_unique<SparseCellStore>(block_cells_);
  copy->bounds_ = bounds_;
  for (const auto& [key, block] : blocks_)
    copy->blocks_.emplace(key, std::make_unique<Block>(*block));
  return copy;
}

}  // namespace slamnav::mapper
