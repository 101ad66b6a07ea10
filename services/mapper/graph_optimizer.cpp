#include "graph_optimizer.hpp"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slamnav::mapper {
namespace {

template <class T>
T wrapped(const T& angle) {
  using std::floor;
  const T two_pi = T(2.0 * M_PI);
  return angle - two_pi * floor((angle + T(M_PI)) / two_pi);
}

// L^T with L L^T = information: whitens a residual so its squared norm is the Mahalanobis cost.
Eigen::Matrix3d whitening(const Eigen::Matrix3d& information) {
  return Eigen::LLT<Eigen::Matrix3d>(information).matrixL().transpose();
}

struct RelativePoseError {
  RelativePoseError(const Pose2& z, const Eigen::Matrix3d& information)
      : z_(z), sqrt_information_(whitening(information)) {}

  template <class T>
  bool operator()(const T* a, const T* b, T* residual) const {
    using std::cos;
    using std::sin;
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    const T ca = cos(a[2]), sa = sin(a[2]);
    Eigen::Matrix<T, 3, 1> r;
    r << ca * dx + sa * dy - T(z_.x), -sa * dx + ca * dy - T(z_.y),
        wrapped(b[2] - a[2] - T(z_.theta));
    Eigen::Map<Eigen::Matrix<T, 3, 1>>{residual} = sqrt_information_.cast<T>() * r;
    return true;
  }

  Pose2 z_;
  Eigen::Matrix3d sqrt_information_;
};

}  // namespace

Eigen::Vector3d constraint_residual(const GraphConstraint& c, const Pose2& a, const Pose2& b) {
  const double pa[3] = {a.x, a.y, a.theta}, pb[3] = {b.x, b.y, b.theta};
  Eigen::Vector3d r;
  RelativePoseError(c.measurement, c.information)(pa, pb, r.data());
  return r;
}

double graph_cost(const std::map<int, Pose2>& poses, const std::vector<GraphConstraint>& edges) {
  double cost = 0.0;
  for (const auto& e : edges)
    cost += 0.5 * constraint_residual(e, poses.at(e.from), poses.at(e.to)).squaredNorm();
  return cost;
}

namespace {

// One Ceres solve over the constraints not rejected; poses are updated in place.
ceres::Solver::Summary solve(std::map<int, Pose2>& poses,
                             const std::vector<GraphConstraint>& constraints,
                             const std::vector<bool>& rejected, int fixed,
                             const PoseGraphOptions& options) {
  std::map<int, std::array<double, 3>> state;
  for (const auto& [id, p] : poses) state[id] = {p.x, p.y, p.theta};
  ceres::Problem problem;
  for (size_t i = 0; i < constraints.size(); ++i) {
    const auto& c = constraints[i];
    const auto a = state.find(c.from), b = state.find(c.to);
    if (a == state.end() || b == state.end())
      throw std::invalid_argument("pose graph: constraint " + std::to_string(c.from) + " -> " +
                                  std::to_string(c.to) + " names a node the graph does not have");
    if (rejected[i]) continue;
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 3, 3, 3>(
        new RelativePoseError(c.measurement, c.information));
    ceres::LossFunction* loss = c.robust ? new ceres::HuberLoss(options.huber_scale) : nullptr;
    problem.AddResidualBlock(cost, loss, a->second.data(), b->second.data());
  }
  const auto f = state.find(fixed);
  if (f != state.end() && problem.HasParameterBlock(f->second.data()))
    problem.SetParameterBlockConstant(f->second.data());
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.max_num_iterations = options.max_iterations;
  solver.num_threads = options.threads;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  for (auto& [id, p] : poses) {
    const auto& s = state.at(id);
    p = Pose2(s[0], s[1], wrap_angle(s[2]));
  }
  return summary;
}

}  // namespace

GraphSolution optimise_pose_graph(std::map<int, Pose2>& poses,
                                  const std::vector<GraphConstraint>& constraints, int fixed,
                                  const PoseGraphOptions& options) {
  std::vector<bool> rejected(constraints.size(), false);
  GraphSolution solution;
  for (int round = 0; round <= options.outlier_rounds; ++round) {
    const auto summary = solve(poses, constraints, rejected, fixed, options);
    if (round == 0) solution.initial_cost = summary.initial_cost;
    solution.final_cost = summary.final_cost;
    solution.iterations += static_cast<int>(summary.iterations.size());
    solution.converged = summary.termination_type == ceres::CONVERGENCE;
    bool dropped = false;
    for (size_t i = 0; i < constraints.size(); ++i) {
      const auto& c = constraints[i];
      if (!c.robust || rejected[i]) continue;
      const double chi2 = constraint_residual(c, poses.at(c.from), poses.at(c.to)).squaredNorm();
      if (chi2 > options.outlier_chi2) {
        rejected[i] = dropped = true;
        solution.rejected.push_back(i);
      }
    }
    if (!dropped) break;
  }
  return solution;
}

}  // namespace slamnav::mapper
