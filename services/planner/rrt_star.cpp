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

// One search: the tree grown from the start, its buckets, and the goal once reached.
class RrtTree {
 public:
  RrtTree(const PlanningGrid& grid, const PlannerConfig& config, const Eigen::Vector2d& start,
          const Eigen::Vector2d& goal)
      : grid_(grid),
        g_(grid.map().geometry()),
        config_(config),
        goal_(goal),
        buckets_(g_, config.rrt_radius) {
    nodes_.push_back({start, -1, 0.0});
    buckets_.add(start, 0);
  }

  // Steers from the nearest node towards `sample`; false when the step is not free. The new
  // node takes the cheapest parent nearby and rewires its neighbours through itself.
  bool grow(const Eigen::Vector2d& sample) {
    const int nearest = buckets_.nearest(sample, [&](int i) { return node(i).p; });
    const Eigen::Vector2d from = node(nearest).p;
    Eigen::Vector2d p = sample;
    if ((p - from).norm() > config_.rrt_step) p = from + (p - from).normalized() * config_.rrt_step;
    if (!free_line(from, p)) return false;
    const std::vector<int> near = near_nodes(p);
    double cost = node(nearest).cost + (p - from).norm();
    const int parent = cheapest_parent(p, near, nearest, cost);
    nodes_.push_back({p, parent, cost});
    const int self = static_cast<int>(nodes_.size()) - 1;
    buckets_.add(p, self);
    rewire(self, near);
    connect_goal(self);
    return true;
  }

  // Start to goal; empty while the goal is not reached.
  std::vector<Eigen::Vector2d> path() const {
    std::vector<Eigen::Vector2d> path;
    for (int i = best_goal_; i != -1; i = node(i).parent) path.push_back(node(i).p);
    std::reverse(path.begin(), path.end());
    return path;
  }

 private:
  struct Node {
    Eigen::Vector2d p;
    int parent;
    double cost;
  };
  const Node& node(int i) const { return nodes_[static_cast<size_t>(i)]; }
  Node& node(int i) { return nodes_[static_cast<size_t>(i)]; }

  // Every cell a -> b crosses (and both beside a corner it passes through) is on the map and
  // passable; a's own cell excepted (the robot may start in the padding).
  bool free_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    const Cell first = g_.world_to_cell(a);
    const auto free = [&](const Cell& c) { return g_.contains(c) && grid_.passable(c); };
    return walk_cells_crossed(
        g_.to_cell_units(a), g_.to_cell_units(b),
        [&](const Cell& c, double) { return c == first || free(c); },
        [&](const Cell& s1, const Cell& s2) { return free(s1) && free(s2); });
  }

  std::vector<int> near_nodes(const Eigen::Vector2d& p) const {
    std::vector<int> near;
    buckets_.within(p, config_.rrt_radius, [&](int i) {
      if ((node(i).p - p).norm() <= config_.rrt_radius) near.push_back(i);
    });
    return near;
  }

  int cheapest_parent(const Eigen::Vector2d& p, const std::vector<int>& near, int parent,
                      double& cost) const {
    for (const int i : near) {
      const double c = node(i).cost + (node(i).p - p).norm();
      if (c < cost && free_line(node(i).p, p)) {
        cost = c;
        parent = i;
      }
    }
    return parent;
  }

  void rewire(int self, const std::vector<int>& near) {
    const Eigen::Vector2d p = node(self).p;
    const double cost = node(self).cost;
    for (const int i : near) {
      Node& n = node(i);
      const double c = cost + (n.p - p).norm();
      if (c < n.cost && free_line(p, n.p)) {
        n.parent = self;
        n.cost = c;
      }
    }
  }

  // A node in reach of the goal with a free line to it connects the goal (as its own node).
  void connect_goal(int self) {
    const Eigen::Vector2d p = node(self).p;
    const double cost = node(self).cost;
    const double to_goal = (p - goal_).norm();
    if (to_goal <= config_.rrt_step && free_line(p, goal_) &&
        (best_goal_ < 0 || cost + to_goal < node(best_goal_).cost)) {
      nodes_.push_back({goal_, self, cost + to_goal});
      best_goal_ = static_cast<int>(nodes_.size()) - 1;
    }
  }

  const PlanningGrid& grid_;
  const GridGeometry& g_;
  const PlannerConfig& config_;
  Eigen::Vector2d goal_;
  std::vector<Node> nodes_;
  Buckets buckets_;
  int best_goal_ = -1;
};

class RrtStar : public Planner {
 public:
  explicit RrtStar(const PlannerConfig& config) : config_(config) {}
  std::string name() const override { return "rrt_star"; }

  PlanResult plan(const PlanningGrid& grid, const Eigen::Vector2d& start,
                  const Eigen::Vector2d& goal) override {
    PlanResult r;
    const GridGeometry& g = grid.map().geometry();
    const auto why = why_unplannable(grid, g.world_to_cell(start), g.world_to_cell(goal));
    if (!why.empty()) return not_found(r, why);
    std::mt19937 rng(static_cast<unsigned>(config_.seed));
    std::uniform_real_distribution<double> ux(g.origin().x(),
                                              g.origin().x() + g.width() * g.resolution());
    std::uniform_real_distribution<double> uy(g.origin().y(),
                                              g.origin().y() + g.height() * g.resolution());
    std::uniform_real_distribution<double> coin(0.0, 1.0);
    RrtTree tree(grid, config_, start, goal);
    for (int it = 0; it < config_.rrt_iterations; ++it) {
      Eigen::Vector2d sample = goal;
      if (coin(rng) >= config_.rrt_goal_bias) {
        // One statement each: a call's arguments are evaluated in the compiler's order.
        sample.y() = uy(rng);
        sample.x() = ux(rng);
      }
      if (tree.grow(sample)) ++r.expanded;
    }
    r.path = tree.path();
    if (r.path.empty())
      return not_found(
          r, "no path found within " + std::to_string(config_.rrt_iterations) + " samples");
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
