#pragma once
// SE(2) pose-graph optimisation with Ceres: nodes are poses, constraints are measured relative
// poses with an information matrix. Loop constraints may be robust: Huber on the whitened
// residual, so a wrong loop that slipped through verification pulls with bounded force, and
// after convergence a robust constraint the others contradict (its squared whitened residual
// above a chi-square bound) is dropped and the graph solved again.
#include <Eigen/Core>
#include <map>
#include <vector>

#include "slamnav/common/pose2.hpp"
#include "slamnav/common/pose_graph.hpp"

namespace slamnav::mapper {

struct PoseGraphOptions {
  int max_iterations = 50;
  double huber_scale = 3.0;  // whitened residual norm (sigmas) where Huber turns linear
  int threads = 1;
  double outlier_chi2 = 16.27;  // chi-square, 3 dof, 99.9 %: a robust constraint beyond is dropped
  int outlier_rounds = 3;       // solve, drop, solve again at most this often
};

struct GraphSolution {
  double initial_cost = 0.0;  // half the sum of squared whitened residuals (robustified)
  double final_cost = 0.0;
  int iterations = 0;
  bool converged = false;
  std::vector<size_t> rejected;  // indices of the robust constraints dropped as outliers
};

// The constraint's residual for poses a and b, whitened by information^(1/2), with the angle
// wrapped: r = L^T [R(a)^T (t_b - t_a) - t_z ; wrap(theta_b - theta_a - theta_z)].
Eigen::Vector3d constraint_residual(const GraphConstraint& c, const Pose2& a, const Pose2& b);
// Half the sum of the squared whitened residuals, without robust losses (g2o's chi2 / 2).
double graph_cost(const std::map<int, Pose2>& poses, const std::vector<GraphConstraint>& edges);

// Moves every node but `fixed` to minimise the constraints' cost (without the rejected ones).
// Constraints naming a missing node throw std::invalid_argument.
GraphSolution optimise_pose_graph(std::map<int, Pose2>& poses,
                                  const std::vector<GraphConstraint>& constraints, int fixed,
                                  const PoseGraphOptions& options = {});

}  // namespace slamnav::mapper
