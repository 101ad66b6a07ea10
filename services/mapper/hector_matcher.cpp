#include "hector_matcher.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

namespace slamnav::mapper {
namespace {

// A Gauss-Newton step this small ends the iterations.
constexpr double kNegligibleCells = 0.01;
constexpr double kNegligibleAngle = 1e-3;
// A Hessian this close to singular (no structure in view) gives no step.
constexpr double kMinHessianDeterminant = 1e-12;

float log_odds_of(double p) {
  return static_cast<float>(std::log(p / (1.0 - p)));
}

}  // namespace

namespace {

// Eq. 13's terms at `pose`: the Hessian, the gradient term and the squared residuals.
struct Linearised {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double cost = 0.0;  // sum of (1 - M)^2
  int used = 0;       // points with a map gradient
};

Linearised linearise(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                     const Pose2& pose) {
  Linearised l;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const auto& p : points) {
    const Eigen::Vector2d world(c * p.x() - s * p.y() + pose.x, s * p.x() + c * p.y() + pose.y);
    const LogOddsGrid::Sample m = grid.sample(world);
    const double r = 1.0 - m.value;
    l.cost += r * r;
    if (m.gradient.isZero()) continue;
    // Eq. 14: dS/dxi = [1 0 -s*px - c*py; 0 1 c*px - s*py].
    const Eigen::Vector3d j(
        m.gradient.x(), m.gradient.y(),
        m.gradient.x() * (-s * p.x() - c * p.y()) + m.gradient.y() * (c * p.x() - s * p.y()));
    l.h.noalias() += j * j.transpose();
    l.b.noalias() += j * r;
    ++l.used;
  }
  return l;
}

// A step that raises the cost is halved this many times before the descent stops.
constexpr int kStepHalvings = 3;

}  // namespace

GaussNewtonFit gauss_newton(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                            const Pose2& start, int iterations, double max_angle_step) {
  Pose2 pose = start;
  Linearised at = linearise(grid, points, pose);
  for (int it = 0; it < iterations; ++it) {
    if (std::abs(at.h.determinant()) < kMinHessianDeterminant) break;
    Eigen::Vector3d step = at.h.ldlt().solve(at.b);
    if (!step.allFinite()) break;
    step.z() = std::clamp(step.z(), -max_angle_step, max_angle_step);
    // The bilinear map is only piecewise smooth: a full step can jump past a wall's peak.
    bool better = false;
    for (int halving = 0; halving <= kStepHalvings && !better; ++halving, step /= 2.0) {
      const Pose2 candidate(pose.x + step.x(), pose.y + step.y(),
                            wrap_angle(pose.theta + step.z()));
      Linearised next = linearise(grid, points, candidate);
      if (next.cost <= at.cost) {
        pose = candidate;
        at = next;
        better = true;
      }
    }
    if (!better) break;
    if (step.head<2>().norm() * 2.0 < kNegligibleCells * grid.resolution() &&
        std::abs(step.z()) * 2.0 < kNegligibleAngle)
      break;
  }
  GaussNewtonFit fit;
  fit.pose = pose;
  fit.hessian = at.h;
  fit.points = at.used;
  fit.residual_rms = points.empty() ? 1.0 : std::sqrt(at.cost / points.size());
  return fit;
}

Pose2 coarse_search(const LogOddsGrid& grid, const std::vector<Eigen::Vector2d>& points,
                    const Pose2& prior, double angle, double angle_step, double xy,
                    int point_step) {
  const int turns = static_cast<int>(angle / angle_step);
  const int shifts = static_cast<int>(xy / grid.resolution());
  const auto step = static_cast<size_t>(point_step);
  Pose2 best = prior;
  double best_score = -1.0;
  std::vector<Eigen::Vector2d> turned;
  for (int a = -turns; a <= turns; ++a) {
    const double theta = prior.theta + a * angle_step;
    const double c = std::cos(theta), s = std::sin(theta);
    turned.clear();
    for (size_t i = 0; i < points.size(); i += step)
      turned.emplace_back(c * points[i].x() - s * points[i].y(),
                          s * points[i].x() + c * points[i].y());
    for (int i = -shifts; i <= shifts; ++i) {
      for (int j = -shifts; j <= shifts; ++j) {
        const Eigen::Vector2d t(prior.x + i * grid.resolution(), prior.y + j * grid.resolution());
        double score = 0.0;
        for (const auto& p : turned) score += grid.sample(p + t).value;
        // Ties keep the pose nearest the prior: the search goes outwards from it in angle.
        if (score > best_score + 1e-9 ||
            (std::abs(score - best_score) <= 1e-9 &&
             std::abs(a) < std::abs(wrap_angle(best.theta - prior.theta)) / angle_step)) {
          best_score = score;
          best = Pose2(t.x(), t.y(), wrap_angle(theta));
        }
      }
    }
  }
  return best;
}

Eigen::Matrix3d fit_covariance(const GaussNewtonFit& fit) {
  if (std::abs(fit.hessian.determinant()) < kMinHessianDeterminant)
    return Eigen::Matrix3d::Identity() * 1e2;  // nothing constrains the pose
  return fit.hessian.inverse() * fit.residual_rms * fit.residual_rms;
}

HectorPyramid::HectorPyramid(const HectorConfig& config) : config_(config) {
  update_.free = log_odds_of(config.free_probability);
  update_.occupied = log_odds_of(config.occupied_probability);
  update_.limit = static_cast<float>(config.log_odds_limit);
  update_.end_margin = 2.0 * config.range_sigma;
  update_.end_margin_fraction = 2.0 * config.range_sigma_fraction;
  for (int level = 0; level < config.levels; ++level)
    levels_.emplace_back(config.resolution * std::pow(2.0, level));
}

GaussNewtonFit HectorPyramid::match(const std::vector<Eigen::Vector2d>& points,
                                    const Pose2& prior) const {
  GaussNewtonFit fit;
  fit.pose = prior;
  if (config_.search_angle > 0.0 || config_.search_xy > 0.0) {
    fit.pose =
        coarse_search(levels_.back(), points, prior, config_.search_angle,
                      config_.search_angle_step, config_.search_xy, config_.search_point_step);
  }
  for (auto level = levels_.rbegin(); level != levels_.rend(); ++level)
    fit = gauss_newton(*level, points, fit.pose, config_.iterations, config_.max_angle_step);
  return fit;
}

bool HectorPyramid::draw(const Pose2& pose, const Eigen::Vector2d& sensor,
                         const std::vector<Eigen::Vector2d>& points) {
  std::vector<Eigen::Vector2d> world;
  world.reserve(points.size());
  for (const auto& p : points) world.push_back(pose.transform(p));
  const Eigen::Vector2d origin = pose.transform(sensor);
  bool drawn = true;
  for (auto& level : levels_) drawn = level.draw(origin, world, update_) && drawn;
  return drawn;
}

size_t HectorPyramid::memory_bytes() const {
  size_t bytes = 0;
  for (const auto& level : levels_) bytes += level.memory_bytes();
  return bytes;
}

}  // namespace slamnav::mapper
