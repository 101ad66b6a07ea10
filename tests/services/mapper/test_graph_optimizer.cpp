// The Ceres pose-graph optimiser against an independent plain Gauss-Newton on the public g2o
// benchmarks, and against deliberately wrong loop closures.
#include <gtest/gtest.h>

#include <Eigen/Sparse>
#include <cmath>
#include <random>

#include "evaluation/pose_graph.hpp"
#include "mapper/graph_optimizer.hpp"

using namespace slamnav;
using namespace slamnav::mapper;

namespace {

// Graphs shipped without vertices (M3500): chain the odometry edges i -> i + 1 from the origin.
std::map<int, Pose2> initial_poses(const eval::PoseGraph& g) {
  if (!g.vertices.empty()) return g.vertices;
  std::map<int, Pose2> poses{{0, Pose2()}};
  for (const auto& e : g.edges)
    if (e.to == e.from + 1 && poses.count(e.from) && !poses.count(e.to))
      poses[e.to] = poses[e.from] * e.measurement;
  return poses;
}

// Plain Gauss-Newton with analytic Jacobians and a sparse Cholesky, node `fixed` held: written
// apart from the optimiser (its own residual and angle wrap) to check it.
double gauss_newton(std::map<int, Pose2> poses, const std::vector<GraphConstraint>& edges,
                    int fixed) {
  std::map<int, int> index;
  for (const auto& [id, p] : poses) index[id] = static_cast<int>(index.size());
  const int n = 3 * static_cast<int>(poses.size());
  auto wrap = [](double a) { return std::atan2(std::sin(a), std::cos(a)); };
  auto cost_of = [&](const std::map<int, Pose2>& at) {
    double cost = 0.0;
    for (const auto& e : edges) {
      const Pose2 &a = at.at(e.from), &b = at.at(e.to);
      const Eigen::Vector2d t = a.rotation().transpose() * (b.translation() - a.translation());
      const Eigen::Vector3d r(t.x() - e.measurement.x, t.y() - e.measurement.y,
                              wrap(b.theta - a.theta - e.measurement.theta));
      cost += 0.5 * r.dot(e.information * r);
    }
    return cost;
  };
  for (int iteration = 0; iteration < 50; ++iteration) {
    std::vector<Eigen::Triplet<double>> h;
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
    for (const auto& e : edges) {
      const Pose2 &a = poses.at(e.from), &b = poses.at(e.to);
      const Eigen::Matrix2d rt = a.rotation().transpose();
      const Eigen::Vector2d d = b.translation() - a.translation();
      const Eigen::Vector2d t = rt * d;
      const Eigen::Vector3d r(t.x() - e.measurement.x, t.y() - e.measurement.y,
                              wrap(b.theta - a.theta - e.measurement.theta));
      Eigen::Matrix2d drt;  // d(R(theta)^T)/d theta
      drt << -std::sin(a.theta), std::cos(a.theta), -std::cos(a.theta), -std::sin(a.theta);
      Eigen::Matrix3d ja = Eigen::Matrix3d::Zero(), jb = Eigen::Matrix3d::Zero();
      ja.block<2, 2>(0, 0) = -rt;
      ja.block<2, 1>(0, 2) = drt * d;
      ja(2, 2) = -1.0;
      jb.block<2, 2>(0, 0) = rt;
      jb(2, 2) = 1.0;
      const int ia = 3 * index[e.from], ib = 3 * index[e.to];
      const Eigen::Matrix3d& w = e.information;
      const Eigen::Matrix3d blocks[2][2] = {{ja.transpose() * w * ja, ja.transpose() * w * jb},
                                            {jb.transpose() * w * ja, jb.transpose() * w * jb}};
      const int at[2] = {ia, ib};
      for (int u = 0; u < 2; ++u)
        for (int v = 0; v < 2; ++v)
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) h.emplace_back(at[u] + i, at[v] + j, blocks[u][v](i, j));
      g.segment<3>(ia) += ja.transpose() * w * r;
      g.segment<3>(ib) += jb.transpose() * w * r;
    }
    const int f = 3 * index[fixed];
    for (int i = 0; i < 3; ++i) h.emplace_back(f + i, f + i, 1e12);
    Eigen::SparseMatrix<double> hessian(n, n);
    hessian.setFromTriplets(h.begin(), h.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(hessian);
    const Eigen::VectorXd dx = solver.solve(-g);
    for (auto& [id, p] : poses) {
      const int i = 3 * index[id];
      p = Pose2(p.x + dx(i), p.y + dx(i + 1), wrap(p.theta + dx(i + 2)));
    }
    if (dx.lpNorm<Eigen::Infinity>() < 1e-9) break;
  }
  return cost_of(poses);
}

void expect_same_optimum(const std::string& file) {
  const auto g = eval::read_g2o(std::string(SLAMNAV_DATASETS) + "/posegraph-2d/" + file);
  const auto& edges = g.edges;
  auto poses = initial_poses(g);
  ASSERT_EQ(poses.size(), g.vertices.empty() ? poses.size() : g.vertices.size());
  const double reference = gauss_newton(poses, edges, poses.begin()->first);
  PoseGraphOptions options;
  options.max_iterations = 1000;
  const auto solution = optimise_pose_graph(poses, edges, poses.begin()->first, options);
  EXPECT_LT(solution.final_cost, solution.initial_cost);
  EXPECT_NEAR(graph_cost(poses, edges), solution.final_cost, 1e-6 * solution.final_cost);
  EXPECT_NEAR(solution.final_cost, reference, 1e-4 * reference) << file;
}

}  // namespace

TEST(GraphOptimizer, IntelReachesTheGaussNewtonOptimum) {
  expect_same_optimum("intel.g2o.gz");
}
TEST(GraphOptimizer, MitReachesTheGaussNewtonOptimum) {
  expect_same_optimum("MIT.g2o.gz");
}
TEST(GraphOptimizer, ManhattanFromOdometryReachesTheGaussNewtonOptimum) {
  expect_same_optimum("manhattan.g2o.gz");
}

TEST(GraphOptimizer, AConstraintToAMissingNodeIsAnError) {
  std::map<int, Pose2> poses{{0, Pose2()}};
  EXPECT_THROW(optimise_pose_graph(poses, {{0, 7, Pose2(1, 0, 0)}}, 0), std::invalid_argument);
}

namespace {
// A square loop of 4 x 25 nodes 0.4 m apart, with the graph mapper's default uncertainties:
// stiff scan-to-submap steps with a heading bias, as real odometry has, one true loop closure at
// every fifth node of the last side and `wrong` false ones between random nodes.
struct Ring {
  std::map<int, Pose2> truth, poses;
  std::vector<GraphConstraint> edges;
};
Ring ring(int wrong, bool robust) {
  Ring r;
  Pose2 p;
  for (int i = 0; i < 100; ++i) {
    r.truth[i] = p;
    p = p * Pose2(0.4, 0.0, (i + 1) % 25 == 0 ? M_PI / 2 : 0.0);
  }
  r.poses[0] = r.truth[0];
  for (int i = 0; i + 1 < 100; ++i) {
    Pose2 z = between(r.truth[i], r.truth[i + 1]);
    z.theta += 0.004;
    r.edges.push_back({i, i + 1, z, information_of(0.02, 0.01), false});
    r.poses[i + 1] = r.poses[i] * z;
  }
  for (int i = 75; i < 100; i += 5)
    r.edges.push_back(
        {i - 75, i, between(r.truth[i - 75], r.truth[i]), information_of(0.05, 0.02), robust});
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> node(0, 99);
  for (int k = 0; k < wrong; ++k) {
    const int a = node(rng), b = node(rng);
    if (a == b) continue;
    r.edges.push_back({a, b, Pose2(0.3, -0.2, 0.5), information_of(0.05, 0.02), robust});
  }
  return r;
}
double worst_error(const Ring& r) {
  double worst = 0.0;
  for (const auto& [id, p] : r.poses)
    worst = std::max(worst, (p.translation() - r.truth.at(id).translation()).norm());
  return worst;
}
}  // namespace

TEST(GraphOptimizer, LoopClosuresRemoveTheOdometryDrift) {
  Ring r = ring(0, true);
  const double before = worst_error(r);
  const auto solution = optimise_pose_graph(r.poses, r.edges, 0);
  EXPECT_GT(before, 1.0);
  EXPECT_LT(worst_error(r), before / 10.0);
  EXPECT_TRUE(solution.rejected.empty());
}

TEST(GraphOptimizer, WrongLoopsAreDroppedAndBendNothing) {
  Ring plain = ring(3, false), robust = ring(3, true), clean = ring(0, true);
  optimise_pose_graph(plain.poses, plain.edges, 0);
  optimise_pose_graph(clean.poses, clean.edges, 0);
  const auto solution = optimise_pose_graph(robust.poses, robust.edges, 0);
  EXPECT_GT(worst_error(plain), 5.0 * worst_error(clean))
      << "without a robust loss, wrong loops bend the map";
  EXPECT_NEAR(worst_error(robust), worst_error(clean), 0.01);
  ASSERT_EQ(solution.rejected.size(), 3u);
  for (size_t i : solution.rejected) EXPECT_GE(i, robust.edges.size() - 3) << "a true loop";
}
