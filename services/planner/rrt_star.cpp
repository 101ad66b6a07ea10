// RRT* (Karaman & Frazzoli 2011) on the pathing map: seeded, so the same map and seed give the
// same path; goal-biased sampling, steering by rrt_step, rewiring within rrt_radius.
#include <algorithm>
#include <cmath>
#include <random>

#include "grid_planner.hpp"

namespace slamnav::planner {
namespace {

// Tree nodes by square buckets of the rewiring radius: the near set is in the 3 x 3 buckets
// around a point, and the nearest node in the first rings that hold one.
class Buckets {
 public:
  Buckets(const GridGeometry& g, double size)
      : origin_(g.origin()),
        size_(size),
        wide_(static_cast<int>(g.width() * g.resolution() / size) + 1),
        high_(static_cast<int>(g.height() * g.resolution() / size) + 1),
        cells_(static_cast<size_t>(wide_ * high_)) {}
  void add(const Eigen::Vector2d& p, int node) { cells_[index(col(p), row(p))].push_back(node); }
  template <class F>
  void within(const Eigen::Vector2d& p, double radius, F&& visit) const {
    const int reach = static_cast<int>(std::ceil(radius / size_));
    for (int r = row(p) - reach; r <= row(p) + reach; ++r) {
      for (int c = col(p) - reach; c <= col(p) + reach; ++c) {
        if (c < 0 || r < 0 || c >= wide_ || r >= high_) continue;
        for (const int n : cells_[index(c, r)]) visit(n);
      }
    }
  }
  // The nearest node; `at(i)` is node i's position. Ring k holds no node closer than (k - 1) sizes.
  template <class At>
  int nearest(const Eigen::Vector2d& p, At&& at) const {
    int best = -1;
    double best_d = INFINITY;
    for (int k = 0; k <= std::max(wide_, high_); ++k) {
      if (best >= 0 && (k - 1) * size_ > best_d) break;
      for (int r = row(p) - k; r <= row(p) + k; ++r) {
        for (int c = col(p) - k; c <= col(p) + k; ++c) {
          if (std::max(std::abs(r - row(p)), std::abs(c - col(p))) != k || c < 0 || r < 0 ||
              c >= wide_ || r >= high_)
            continue;
          for (const int n : cells_[index(c, r)]) {
            const double d = (at(n) - p).norm();
            if (d < best_d) {
              best_d = d;
              best = n;
            }
          }
        }
      }
    }
    return best;
  }

 private:
  int col(const Eigen::Vector2d& p) const {
    return std::clamp(static_cast<int>((p.x() - origin_.x()) / size_), 0, wide_ - 1);
  }
  int row(const Eigen::Vector2d& p) const {
    return std::clamp(static_cast<int>((p.y() - origin_.y()) / size_), 0, high_ - 1);
  }
  size_t index(int c, int r) const { return static_cast<size_t>(r * wide_ + c); }
  Eigen::Vector2d origin_;
  double size_;
  int wide_, high_;
  std::vector<std::vector<int>> cells_;
};

class RrtStar : public Planner {
 public:
  explicit RrtStar(const PlannerConfig& config) : config_(config) {}
  std::string name() const override { return "rrt_star"; }

  PlanResult plan(const PlanningGrid& grid, const Eigen::Vector2d& start,
                  const Eigen::Vector2d& goal) override {
    PlanResult r;
    const GridGeometry& g = grid.map().geometry();
    const Cell gc = g.world_to_cell(goal), sc = g.world_to_cell(start);
    if (!g.contains(gc) || !g.contains(sc) || !grid.passable(gc)) {
      r.reason = "the goal is blocked or outside the map";
      return r;
    }
    if (!grid.connected(sc, gc)) {
      r.reason = "no path: the goal is not connected to the start";
      return r;
    }
    std::mt19937 rng(static_cast<unsigned>(config_.seed));
    std::uniform_real_distribution<double> ux(g.origin().x(),
                                              g.origin().x() + g.width() * g.resolution());
    std::uniform_real_distribution<double> uy(g.origin().y(),
                                              g.origin().y() + g.height() * g.resolution());
    std::uniform_real_distribution<double> coin(0.0, 1.0);
    struct Node {
      Eigen::Vector2d p;
      int parent;
      double cost;
    };
    std::vector<Node> nodes = {{start, -1, 0.0}};
    Buckets buckets(g, config_.rrt_radius);
    buckets.add(start, 0);
    int best_goal = -1;
    const auto free_line = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      const double len = (b - a).norm();
      const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * g.resolution()))));
      for (int k = 1; k <= steps; ++k) {
        const Cell c = g.world_to_cell(a + (b - a) * (static_cast<double>(k) / steps));
        if (!g.contains(c) || !grid.passable(c)) return false;
      }
      return true;
    };
    for (int it = 0; it < config_.rrt_iterations; ++it) {
      const Eigen::Vector2d sample =
          coin(rng) < config_.rrt_goal_bias ? goal : Eigen::Vector2d(ux(rng), uy(rng));
      const int nearest =
          buckets.nearest(sample, [&](int i) { return nodes[static_cast<size_t>(i)].p; });
      Eigen::Vector2d p = sample;
      const Eigen::Vector2d from = nodes[static_cast<size_t>(nearest)].p;
      if ((p - from).norm() > config_.rrt_step)
        p = from + (p - from).normalized() * config_.rrt_step;
      if (!free_line(from, p)) continue;
      // Choose the cheapest parent nearby, then rewire the neighbours through the new node.
      std::vector<int> near;
      buckets.within(p, config_.rrt_radius, [&](int i) {
        if ((nodes[static_cast<size_t>(i)].p - p).norm() <= config_.rrt_radius) near.push_back(i);
      });
      int parent = nearest;
      double cost = nodes[static_cast<size_t>(nearest)].cost + (p - from).norm();
      for (const int i : near) {
        const double c =
            nodes[static_cast<size_t>(i)].cost + (nodes[static_cast<size_t>(i)].p - p).norm();
        if (c < cost && free_line(nodes[static_cast<size_t>(i)].p, p)) {
          cost = c;
          parent = i;
        }
      }
      nodes.push_back({p, parent, cost});
      const int self = static_cast<int>(nodes.size()) - 1;
      buckets.add(p, self);
      for (const int i : near) {
        Node& n = nodes[static_cast<size_t>(i)];
        const double c = cost + (n.p - p).norm();
        if (c < n.cost && free_line(p, n.p)) {
          n.parent = self;
          n.cost = c;
        }
      }
      ++r.expanded;
      // A node in reach of the goal with a free line to it connects the goal (as its own node).
      const double to_goal = (p - goal).norm();
      if (to_goal <= config_.rrt_step && free_line(p, goal) &&
          (best_goal < 0 || cost + to_goal < nodes[static_cast<size_t>(best_goal)].cost)) {
        nodes.push_back({goal, self, cost + to_goal});
        best_goal = static_cast<int>(nodes.size()) - 1;
      }
    }
    if (best_goal < 0) {
      r.reason = "no path found within " + std::to_string(config_.rrt_iterations) + " samples";
      return r;
    }
    for (int i = best_goal; i != -1; i = nodes[static_cast<size_t>(i)].parent)
      r.path.push_back(nodes[static_cast<size_t>(i)].p);
    std::reverse(r.path.begin(), r.path.end());
    r.found = true;
    r.length = path_length(r.path);
    r.cost = r.length;
    return r;
  }

 private:
  PlannerConfig config_;
};

}  // namespace

std::unique_ptr<Planner> make_rrt_star(const PlannerConfig& config) {
  return std::make_unique<RrtStar>(config);
}

}  // namespace slamnav::planner
