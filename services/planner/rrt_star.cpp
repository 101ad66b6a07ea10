// RRT* (Karaman & Frazzoli 2011) on the pathing map: seeded, so the same map and seed give the
// same path; goal-biased sampling, steering by rrt_step, rewiring within rrt_radius.
#include <cmath>
#include <random>

#include "grid_planner.hpp"

namespace slamnav::planner {
namespace {

class RrtStar : public Planner {
 public:
  explicit RrtStar(const PlannerConfig& config) : config_(config) {}
  std::string name() const override { return "rrt_star"; }

  PlanResult plan(const PlanningGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) override {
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
    std::uniform_real_distribution<double> ux(g.origin().x(), g.origin().x() + g.width() * g.resolution());
    std::uniform_real_distribution<double> uy(g.origin().y(), g.origin().y() + g.height() * g.resolution());
    std::uniform_real_distribution<double> coin(0.0, 1.0);
    struct Node {
      Eigen::Vector2d p;
      int parent;
      double cost;
    };
    std::vector<Node> nodes = {{start, -1, 0.0}};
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
      const Eigen::Vector2d sample = coin(rng) < config_.rrt_goal_bias ? goal : Eigen::Vector2d(ux(rng), uy(rng));
      int nearest = 0;
      double best = INFINITY;
      for (size_t i = 0; i < nodes.size(); ++i) {
        const double d = (nodes[i].p - sample).squaredNorm();
        if (d < best) {
          best = d;
          nearest = static_cast<int>(i);
        }
      }
      Eigen::Vector2d p = sample;
      const Eigen::Vector2d from = nodes[static_cast<size_t>(nearest)].p;
      if ((p - from).norm() > config_.rrt_step) p = from + (p - from).normalized() * config_.rrt_step;
      if (!free_line(from, p)) continue;
      // Choose the cheapest parent nearby, then rewire the neighbours through the new node.
      std::vector<int> near;
      for (size_t i = 0; i < nodes.size(); ++i) {
        if ((nodes[i].p - p).norm() <= config_.rrt_radius) near.push_back(static_cast<int>(i));
      }
      int parent = nearest;
      double cost = nodes[static_cast<size_t>(nearest)].cost + (p - from).norm();
      for (const int i : near) {
        const double c = nodes[static_cast<size_t>(i)].cost + (nodes[static_cast<size_t>(i)].p - p).norm();
        if (c < cost && free_line(nodes[static_cast<size_t>(i)].p, p)) {
          cost = c;
          parent = i;
        }
      }
      nodes.push_back({p, parent, cost});
      const int self = static_cast<int>(nodes.size()) - 1;
      for (const int i : near) {
        Node& n = nodes[static_cast<size_t>(i)];
        const double c = cost + (n.p - p).norm();
        if (c < n.cost && free_line(p, n.p)) {
          n.parent = self;
          n.cost = c;
        }
      }
      ++r.expanded;
      if ((p - goal).norm() < g.resolution() && (best_goal < 0 || cost < nodes[static_cast<size_t>(best_goal)].cost)) best_goal = self;
    }
    if (best_goal < 0) {
      r.reason = "no path found within " + std::to_string(config_.rrt_iterations) + " samples";
      return r;
    }
    for (int i = best_goal; i != -1; i = nodes[static_cast<size_t>(i)].parent) r.path.push_back(nodes[static_cast<size_t>(i)].p);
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

std::unique_ptr<Planner> make_rrt_star(const PlannerConfig& config) { return std::make_unique<RrtStar>(config); }

}  // namespace slamnav::planner
