#pragma once
// A guide for A*+ on big maps: the exact cost-to-go of the goal over a coarse grid (blocks of
// `block` x `block` cells), by Dijkstra. The octile heuristic ignores walls and the obstacle
// cost, so a far goal behind a wall makes A*+ expand most of the map (137 k cells on the
// office); the coarse cost-to-go knows the detour, and A*+ then expands little more than the
// corridor of its path. It is not admissible (a block's cost is an estimate), so A*+ with it
// is within a few per cent of the optimum, measured in bench_planner and tested.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace slamnav::planner {

class PlanningGrid;

class CoarseCostToGo {
 public:
  // Cost-to-go of padded cell `goal` (index into the padded arrays) for the blocks up to a
  // margin beyond the block of padded cell `start`.
  void compute(const PlanningGrid& grid, int goal, int start, int block, bool use_cost);
  // Estimated cost from padded cell `i` to the goal (infinity where no block path exists).
  float at(int i) const {
    const int c = (i % padded_width_ - 1) / block_, r = (i / padded_width_ - 1) / block_;
    return std::min(cost_[static_cast<size_t>(r * blocks_wide_ + c)], horizon_);
  }

 private:
  // Which blocks are passable and what entering them costs: once per map.
  void build_blocks(const PlanningGrid& grid, int block, bool use_cost);
  uint64_t version_ = 0;
  bool use_cost_ = false;
  float horizon_ = 0.0f;
  int block_ = 1, blocks_wide_ = 0, blocks_high_ = 0, padded_width_ = 0;
  std::vector<float> cost_;
  std::vector<uint8_t> passable_;
  std::vector<float> entry_cost_;  // mean extra cost of entering a passable cell of the block
};

}  // namespace slamnav::planner
