#include "coarse_heuristic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "grid_planner.hpp"

namespace slamnav::planner {

void CoarseCostToGo::build_blocks(const PlanningGrid& grid, int block, bool use_cost) {
  const int w = grid.map().geometry().width(), h = grid.map().geometry().height();
  block_ = block;
  padded_width_ = grid.padded_width();
  blocks_wide_ = (w + block - 1) / block;
  blocks_high_ = (h + block - 1) / block;
  const size_t n = static_cast<size_t>(blocks_wide_) * static_cast<size_t>(blocks_high_);
  passable_.assign(n, 0);
  entry_cost_.assign(n, 0.0f);
  std::vector<int> count(n, 0);
  const auto& pass = grid.padded_passable();
  const auto& obstacle = grid.padded_obstacle_cost();
  const auto& unknown = grid.padded_unknown_cost();
  for (int r = 0; r < h; ++r) {
    const size_t row_base = static_cast<size_t>(r / block) * static_cast<size_t>(blocks_wide_);
    for (int c = 0; c < w; ++c) {
      const size_t i = static_cast<size_t>(r + 1) * static_cast<size_t>(padded_width_) +
                       static_cast<size_t>(c + 1);
      if (!pass[i]) continue;
      const size_t b = row_base + static_cast<size_t>(c / block);
      passable_[b] = 1;
      entry_cost_[b] += unknown[i] + (use_cost ? obstacle[i] : 0.0f);
      ++count[b];
    }
  }
  // The mean over the block's passable cells: a path crosses the block through some of them.
  for (size_t b = 0; b < n; ++b) {
    if (count[b] > 0) entry_cost_[b] /= static_cast<float>(count[b]);
  }
}

void CoarseCostToGo::compute(const PlanningGrid& grid, int goal, int start, int block,
                             bool use_cost) {
  if (grid.version() != version_ || block != block_ || use_cost != use_cost_) {
    build_blocks(grid, block, use_cost);
    version_ = grid.version();
    use_cost_ = use_cost;
  }
  // Dijkstra from the goal's block; crossing a block takes `block` steps, each entering a cell.
  cost_.assign(passable_.size(), std::numeric_limits<float>::infinity());
  const int gc = (goal % padded_width_ - 1) / block, gr = (goal / padded_width_ - 1) / block;
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost_[static_cast<size_t>(gr * blocks_wide_ + gc)] = 0.0f;
  open.push({0.0f, gr * blocks_wide_ + gc});
  const auto scale = static_cast<float>(block);
  // The search stops a margin beyond the start's block: A*+ strays little further, and a block
  // never reached is at least `horizon_` away.
  const int start_block =
      ((start / padded_width_ - 1) / block) * blocks_wide_ + (start % padded_width_ - 1) / block;
  float stop_at = std::numeric_limits<float>::infinity();
  horizon_ = stop_at;
  while (!open.empty()) {
    const auto [d, b] = open.top();
    open.pop();
    if (d > cost_[static_cast<size_t>(b)]) continue;
    if (d > stop_at) {
      horizon_ = d;
      break;
    }
    if (b == start_block) stop_at = 1.25f * d + 4.0f * scale;
    const int bc = b % blocks_wide_, br = b / blocks_wide_;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int nc = bc + dc, nr = br + dr;
        if ((dr == 0 && dc == 0) || nc < 0 || nr < 0 || nc >= blocks_wide_ || nr >= blocks_high_)
          continue;
        const auto j = static_cast<size_t>(nr * blocks_wide_ + nc);
        if (!passable_[j]) continue;
        const bool diagonal = dr != 0 && dc != 0;
        if (diagonal && (!passable_[static_cast<size_t>(br * blocks_wide_ + nc)] ||
                         !passable_[static_cast<size_t>(nr * blocks_wide_ + bc)]))
          continue;
        // From block j towards the goal: the cells of b entered on the way.
        const float step =
            scale * ((diagonal ? 1.41421356f : 1.0f) + entry_cost_[static_cast<size_t>(b)]);
        if (d + step < cost_[j]) {
          cost_[j] = d + step;
          open.push({d + step, static_cast<int>(j)});
        }
      }
    }
  }
}

}  // namespace slamnav::planner
