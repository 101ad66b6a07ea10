// Phi* (Nash, Koenig, Likhachev 2009): Basic Theta*'s any-angle updates kept incrementally.
// The search runs backwards, rooted at the goal, so the robot moving only re-keys the open
// list; after a map change only the vertices whose path crosses a changed cell are reset and
// re-reached from their surviving neighbours, and vertices next to cells that got cheaper are
// re-expanded. Differences to the paper, because of the obstacle cost: a line's cost is the
// integral of (1 + obstacle + unknown cost) along it (walked cell by cell, which also gives
// its visibility), so the paper's angle ranges, which only answer visibility, are not used;
// of the two Theta* candidates (through the expanded vertex, or straight from its parent) the
// cheaper wins.
#include <algorithm>
#include <cmath>
#include <limits>

#include "coarse_heuristic.hpp"
#include "grid_planner.hpp"

namespace slamnav::planner {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
enum : uint8_t { kNew = 0, kOpen = 1, kClosed = 2 };

class PhiStar : public Planner {
 public:
  explicit PhiStar(const PlannerConfig& config) : config_(config) {}
  std::string name() const override { return "phi_star"; }

  PlanResult plan(const PlanningGrid& grid, const Eigen::Vector2d& start_w,
                  const Eigen::Vector2d& goal_w) override {
    PlanResult r;
    const GridGeometry& g = grid.map().geometry();
    const Cell start = g.world_to_cell(start_w), goal = g.world_to_cell(goal_w);
    if (const auto why = why_unplannable(grid, start, goal); !why.empty()) return not_found(r, why);
    pw_ = grid.padded_width();
    const int32_t s = (start.row + 1) * pw_ + start.col + 1,
                  t = (goal.row + 1) * pw_ + goal.col + 1;
    if (t != goal_ || pass_.size() != grid.padded_passable().size()) {
      reset(grid, t);
    } else if (grid.version() != version_) {
      repair(grid);
    }
    start_ = s;
    guided_ = config_.coarse_block > 1;
    if (guided_)
      coarse_.compute(grid, s, t, config_.coarse_block, true);  // cost-to-go of the start
    rekey();
    r.expanded = search();
    if (!std::isfinite(g_[static_cast<size_t>(s)])) return not_found(r, "no path found");
    for (int32_t i = s; i != -1; i = parent_[static_cast<size_t>(i)]) {
      r.cells.push_back({i % pw_ - 1, i / pw_ - 1});
      r.path.push_back(g.cell_center(r.cells.back()));
    }
    r.found = true;
    r.cost = g_[static_cast<size_t>(s)];
    r.length = path_length(r.path);
    return r;
  }

 private:
  using Entry = OpenEntry;

  void snapshot(const PlanningGrid& grid) {
    version_ = grid.version();
    pass_ = grid.padded_passable();
    const auto& obstacle = grid.padded_obstacle_cost();
    const auto& unknown = grid.padded_unknown_cost();
    cell_cost_.resize(pass_.size());
    for (size_t i = 0; i < pass_.size(); ++i) cell_cost_[i] = 1.0f + obstacle[i] + unknown[i];
  }

  void reset(const PlanningGrid& grid, int32_t goal) {
    snapshot(grid);
    const size_t n = pass_.size();
    g_.assign(n, kInf);
    parent_.assign(n, -1);
    state_.assign(n, kNew);
    open_.clear();
    goal_ = goal;
    g_[static_cast<size_t>(goal)] = 0.0f;
    state_[static_cast<size_t>(goal)] = kOpen;
    open_.push_back({0.0f, 0.0f, goal});
  }

  bool walkable(int32_t i) const { return pass_[static_cast<size_t>(i)] != 0 || i == start_; }

  Eigen::Vector2d centre(int32_t i) const { return {i % pw_ + 0.5, i / pw_ + 0.5}; }
  int32_t index(const Cell& c) const { return c.row * pw_ + c.col; }

  // Cost of the straight line between the centres of padded cells a and b: the integral of
  // each crossed cell's cost over the length inside it; infinity when it touches a blocked
  // cell (a's own excepted: the robot may start in the padding).
  float line_cost(int32_t a, int32_t b) const {
    const int dx = b % pw_ - a % pw_, dy = b / pw_ - a / pw_;
    const float length = std::sqrt(static_cast<float>(dx * dx + dy * dy));
    float cost = 0.0f, t_prev = 0.0f;
    const bool open = walk_cells_crossed(
        centre(a), centre(b),
        [&](const Cell& c, double t) {
          const int32_t i = index(c);
          if (i != a && !walkable(i)) return false;
          cost += (static_cast<float>(t) - t_prev) * length * cell_cost_[static_cast<size_t>(i)];
          t_prev = static_cast<float>(t);
          return true;
        },
        [&](const Cell& s1, const Cell& s2) { return walkable(index(s1)) && walkable(index(s2)); });
    return open ? cost : kInf;
  }

  float h(int32_t i) const {
    const int dx = std::abs(i % pw_ - start_ % pw_), dy = std::abs(i / pw_ - start_ / pw_);
    const float octile =
        static_cast<float>(std::max(dx, dy)) + 0.41421356f * static_cast<float>(std::min(dx, dy));
    return guided_ ? std::max(octile, coarse_.at(i) - static_cast<float>(config_.coarse_block))
                   : octile;
  }

  void push(int32_t i) {
    state_[static_cast<size_t>(i)] = kOpen;
    open_.push_back({g_[static_cast<size_t>(i)] + h(i), g_[static_cast<size_t>(i)], i});
    std::push_heap(open_.begin(), open_.end(), std::greater<>{});
  }

  // Theta*'s update of v from the expanded vertex u: through u, or straight from u's parent.
  void update_vertex(int32_t u, int32_t v) {
    const auto su = static_cast<size_t>(u), sv = static_cast<size_t>(v);
    float best = g_[sv];
    int32_t best_parent = -1;
    const float through = g_[su] + line_cost(u, v);
    if (through < best) {
      best = through;
      best_parent = u;
    }
    const int32_t p = parent_[su];
    if (p >= 0) {
      const float straight = g_[static_cast<size_t>(p)] + line_cost(p, v);
      if (straight < best) {
        best = straight;
        best_parent = p;
      }
    }
    if (best_parent < 0) return;
    g_[sv] = best;
    parent_[sv] = best_parent;
    push(v);
  }

  size_t search() {
    size_t expanded = 0;
    const int offsets[8] = {1, -1, pw_, -pw_, pw_ + 1, pw_ - 1, -pw_ + 1, -pw_ - 1};
    while (!open_.empty()) {
      const Entry e = open_.front();
      const auto i = static_cast<size_t>(e.i);
      if (state_[i] != kOpen || e.g != g_[i]) {  // stale: the vertex was re-queued or reset since
        std::pop_heap(open_.begin(), open_.end(), std::greater<>{});
        open_.pop_back();
        continue;
      }
      if (e.key >= g_[static_cast<size_t>(start_)]) break;
      std::pop_heap(open_.begin(), open_.end(), std::greater<>{});
      open_.pop_back();
      state_[i] = kClosed;
      ++expanded;
      for (int k = 0; k < 8; ++k) {
        const int32_t v = e.i + offsets[k];
        if (!walkable(v)) continue;
        if (k >= 4) {
          const int dc = offsets[k] - (offsets[k] > 0 ? pw_ : -pw_), dr = offsets[k] - dc;
          if (!walkable(e.i + dc) || !walkable(e.i + dr)) continue;
        }
        update_vertex(e.i, v);
      }
    }
    return expanded;
  }

  // The open list keyed for the current start.
  void rekey() {
    std::vector<Entry> keep;
    keep.reserve(open_.size());
    for (const auto& e : open_) {
      const auto i = static_cast<size_t>(e.i);
      if (state_[i] == kOpen && e.g == g_[i]) keep.push_back({g_[i] + h(e.i), g_[i], e.i});
    }
    std::make_heap(keep.begin(), keep.end(), std::greater<>{});
    open_.swap(keep);
  }

  // The cells that got worse (blocked or costlier) since the snapshot, with their bounding
  // box, and those that got cheaper.
  struct Changes {
    std::vector<uint8_t> worse;
    std::vector<int32_t> better;
    int c0 = 0, c1 = -1, r0 = 0, r1 = -1;
  };
  enum : uint8_t { kUnmarked = 0, kKept = 1, kAffected = 2 };

  void repair(const PlanningGrid& grid);
  Changes changes_since_snapshot(const PlanningGrid& grid) const;
  bool crosses_worse(const Changes& changes, int32_t a, int32_t b) const;
  std::vector<uint8_t> affected_vertices(const Changes& changes) const;
  std::vector<int32_t> reset_affected(const std::vector<uint8_t>& mark);
  void reopen(const std::vector<int32_t>& reset, const std::vector<int32_t>& better);

  PlannerConfig config_;
  bool guided_ = false;
  CoarseCostToGo coarse_;  // as A*+'s guide, towards the start
  int pw_ = 0;
  int32_t goal_ = -1, start_ = -1;
  uint64_t version_ = 0;
  std::vector<uint8_t> pass_;     // the map the tree was built on
  std::vector<float> cell_cost_;  // per metre: 1 + obstacle + unknown cost
  std::vector<float> g_;          // cost to the goal
  std::vector<int32_t> parent_;   // towards the goal (any cell in sight, not only a neighbour)
  std::vector<uint8_t> state_;
  std::vector<Entry> open_;  // a heap, with stale entries skipped
};

// After a map change: reset the vertices whose path crosses a worse cell, let them take what
// their surviving neighbours offer, and re-expand the neighbours of cheaper cells.
void PhiStar::repair(const PlanningGrid& grid) {
  const Changes changes = changes_since_snapshot(grid);
  const std::vector<uint8_t> mark = affected_vertices(changes);
  snapshot(grid);
  reopen(reset_affected(mark), changes.better);
  if (state_[static_cast<size_t>(goal_)] != kOpen) push(goal_);
}

PhiStar::Changes PhiStar::changes_since_snapshot(const PlanningGrid& grid) const {
  const auto& pass = grid.padded_passable();
  const auto& obstacle = grid.padded_obstacle_cost();
  const auto& unknown = grid.padded_unknown_cost();
  const size_t n = pass.size();
  Changes ch;
  ch.worse.assign(n, 0);
  ch.c0 = pw_;
  ch.r0 = static_cast<int>(n) / pw_;
  for (size_t i = 0; i < n; ++i) {
    const float cost = 1.0f + obstacle[i] + unknown[i];
    if (pass[i] == pass_[i] && cost == cell_cost_[i]) continue;
    if (pass[i] < pass_[i] || (pass[i] == pass_[i] && cost > cell_cost_[i])) {
      ch.worse[i] = 1;
      const int c = static_cast<int>(i) % pw_, r = static_cast<int>(i) / pw_;
      ch.c0 = std::min(ch.c0, c);
      ch.c1 = std::max(ch.c1, c);
      ch.r0 = std::min(ch.r0, r);
      ch.r1 = std::max(ch.r1, r);
    } else {
      ch.better.push_back(static_cast<int32_t>(i));
    }
  }
  return ch;
}

// The line between a and b touches a worse cell (one it crosses, or one beside a corner it
// passes through): walked only when its box meets the changed box.
bool PhiStar::crosses_worse(const Changes& ch, int32_t a, int32_t b) const {
  if (std::max(a % pw_, b % pw_) < ch.c0 || std::min(a % pw_, b % pw_) > ch.c1 ||
      std::max(a / pw_, b / pw_) < ch.r0 || std::min(a / pw_, b / pw_) > ch.r1) {
    return false;
  }
  const auto worse = [&](const Cell& c) { return ch.worse[static_cast<size_t>(index(c))] != 0; };
  return !walk_cells_crossed(
      centre(a), centre(b), [&](const Cell& c, double) { return !worse(c); },
      [&](const Cell& s1, const Cell& s2) { return !worse(s1) && !worse(s2); });
}

// A vertex is affected when it, its parent or the line between them is on a worse cell, or
// its parent is affected. Each chain towards the goal is followed until a vertex already
// judged; everything below an affected vertex is affected, above it the chain is kept.
std::vector<uint8_t> PhiStar::affected_vertices(const Changes& ch) const {
  const size_t n = ch.worse.size();
  std::vector<uint8_t> mark(n, kUnmarked);
  std::vector<int32_t> chain;
  for (size_t v = 0; v < n; ++v) {
    if (state_[v] == kNew || mark[v] != kUnmarked) continue;
    chain.clear();
    int32_t i = static_cast<int32_t>(v);
    uint8_t verdict = kKept;
    while (true) {
      const auto si = static_cast<size_t>(i);
      if (mark[si] != kUnmarked) {
        verdict = mark[si];
        break;
      }
      chain.push_back(i);
      const int32_t p = parent_[si];
      if (p < 0) {
        verdict = ch.worse[si] ? kAffected : kKept;
        break;
      }
      if (ch.worse[si] || crosses_worse(ch, p, i)) {
        verdict = kAffected;
        break;
      }
      i = p;
    }
    bool below = verdict == kAffected;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const auto si = static_cast<size_t>(*it);
      if (!below && (ch.worse[si] || (parent_[si] >= 0 && crosses_worse(ch, parent_[si], *it))))
        below = true;
      mark[si] = below ? kAffected : kKept;
    }
  }
  return mark;
}

// The affected vertices (but the goal) back to new; returns them.
std::vector<int32_t> PhiStar::reset_affected(const std::vector<uint8_t>& mark) {
  std::vector<int32_t> reset;
  for (size_t v = 0; v < mark.size(); ++v) {
    if (mark[v] != kAffected || static_cast<int32_t>(v) == goal_) continue;
    g_[v] = kInf;
    parent_[v] = -1;
    state_[v] = kNew;
    reset.push_back(static_cast<int32_t>(v));
  }
  return reset;
}

// Reset vertices take what their surviving neighbours offer; vertices next to cheaper cells
// are expanded again so the saving spreads.
void PhiStar::reopen(const std::vector<int32_t>& reset, const std::vector<int32_t>& better) {
  const int offsets[8] = {1, -1, pw_, -pw_, pw_ + 1, pw_ - 1, -pw_ + 1, -pw_ - 1};
  for (const int32_t v : reset) {
    if (!walkable(v)) continue;
    for (const int off : offsets) {
      const int32_t u = v + off;
      if (state_[static_cast<size_t>(u)] == kClosed) update_vertex(u, v);
    }
  }
  for (const int32_t c : better) {
    for (const int off : offsets) {
      const auto u = static_cast<size_t>(c + off);
      if (state_[u] == kClosed) push(c + off);
    }
  }
}

}  // namespace

std::unique_ptr<Planner> make_phi_star(const PlannerConfig& config) {
  return std::make_unique<PhiStar>(config);
}

}  // namespace slamnav::planner
