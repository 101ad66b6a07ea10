#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

#include "scan_matcher.hpp"

namespace slamnav::mapper {

MatchQuality evaluate_match(const ScanMap& map, const std::vector<Eigen::Vector2d>& points,
                            const Pose2& pose, double inlier_distance) {
  MatchQuality q;
  const Eigen::Matrix2d rot = pose.rotation();
  const Eigen::Vector2d t = pose.translation();
  int inliers = 0;
  double sum2 = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector2d w = rot * p + t;
    const ReferencePoint* ref = map.nearest(w);
    if (ref == nullptr) continue;  // new ground: says nothing about the fit
    ++q.covered;
    // Along a wall the distance that counts is the one across it: sparse far beams land
    // between reference points.
    const Eigen::Vector2d e = w - ref->position;
    const double across = ref->normal.dot(e);
    const double d2 = ref->normal.isZero() ? e.squaredNorm() : across * across;
    if (d2 > inlier_distance * inlier_distance) continue;
    ++inliers;
    sum2 += d2;
  }
  q.quality = q.covered > 0 ? static_cast<double>(inliers) / q.covered : 0.0;
  q.overlap =
      points.empty() ? 0.0 : static_cast<double>(inliers) / static_cast<double>(points.size());
  q.rms = inliers > 0 ? std::sqrt(sum2 / inliers) : 0.0;
  return q;
}

namespace {

// The Gauss-Newton system of one iteration, H delta = -g, over (x, y, theta).
struct NormalEquations {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  double residual2 = 0.0;
  int used = 0;
};

// The correspondence gate at iteration `it`: it shrinks over the first half, so far matches
// pull a bad prior in and near ones refine. Returns the share of the shrinking done (1: done).
double shrink_fraction(int it, const MatchConfig& config) {
  return std::min(1.0, 2.0 * it / std::max(1, config.max_iterations));
}

// Point-to-point term, Cauchy-weighted: e = w - q, J = [I | dw/dtheta].
void add_point_to_point(NormalEquations& eq, const Eigen::Vector2d& e, const Eigen::Vector2d& dw,
                        double k2) {
  const double w_robust = 1.0 / (1.0 + e.squaredNorm() / k2);
  Eigen::Matrix<double, 2, 3> j;
  j << 1.0, 0.0, dw.x(), 0.0, 1.0, dw.y();
  eq.h.noalias() += w_robust * j.transpose() * j;
  eq.g.noalias() += w_robust * j.transpose() * e;
  eq.residual2 += e.squaredNorm();
  ++eq.used;
}

// Point-to-line term, Cauchy-weighted: r = n . (w - q), J = [n^T, n . dw/dtheta].
void add_point_to_line(NormalEquations& eq, const Eigen::Vector2d& n, const Eigen::Vector2d& e,
                       const Eigen::Vector2d& dw, double k2) {
  const double r = n.dot(e);
  const double w_robust = 1.0 / (1.0 + r * r / k2);
  const Eigen::Vector3d j{n.x(), n.y(), n.dot(dw)};
  eq.h.noalias() += w_robust * j * j.transpose();
  eq.g.noalias() += w_robust * r * j;
  eq.residual2 += r * r;
  ++eq.used;
}

// The system over every point with a reference within the gate, at `pose`.
NormalEquations linearise(const ScanMap& map, const std::vector<Eigen::Vector2d>& points,
                          const Pose2& pose, double gate, bool point_to_point,
                          const MatchConfig& config) {
  NormalEquations eq;
  const double gate2 = gate * gate;
  const double k2 = config.robust_scale * config.robust_scale;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const auto& p : points) {
    const Eigen::Vector2d w{c * p.x() - s * p.y() + pose.x, s * p.x() + c * p.y() + pose.y};
    const ReferencePoint* ref = map.nearest(w);
    if (ref == nullptr) continue;
    const Eigen::Vector2d e = w - ref->position;
    if (e.squaredNorm() > gate2) continue;
    const Eigen::Vector2d dw{-s * p.x() - c * p.y(), c * p.x() - s * p.y()};  // d w / d theta
    // Corners and clutter have no line to slide along: point-to-point there.
    if (point_to_point || ref->normal.isZero()) {
      add_point_to_point(eq, e, dw, k2);
    } else {
      add_point_to_line(eq, ref->normal, e, dw, k2);
    }
  }
  return eq;
}

// A weak pull to the prior: directions the scan cannot fix (a corridor's length) keep
// odometry. Adds lambda (I, pose - guess) to the system, lambda = prior_weight x points used.
void add_prior(NormalEquations& eq, const Pose2& pose, const Pose2& guess,
               const MatchConfig& config) {
  const double lambda = config.prior_weight * eq.used;
  const Eigen::Vector3d off{pose.x - guess.x, pose.y - guess.y,
                            wrap_angle(pose.theta - guess.theta)};
  eq.h += lambda * Eigen::Matrix3d::Identity();
  eq.g += lambda * off;
}

}  // namespace

MatchResult PointToLineIcp::match(const ScanMap& map, const std::vector<Eigen::Vector2d>& points,
                                  const Pose2& guess) {
  MatchResult result;
  Pose2 pose = guess;
  NormalEquations eq;
  eq.h = Eigen::Matrix3d::Identity();
  for (int it = 0; it < config_.max_iterations; ++it) {
    const double f = shrink_fraction(it, config_);
    const double gate =
        config_.max_correspondence + f * (config_.min_correspondence - config_.max_correspondence);
    const bool point_to_point = it < config_.point_to_point_iterations;
    eq = linearise(map, points, pose, gate, point_to_point, config_);
    result.iterations = it + 1;
    if (eq.used < 3) break;
    add_prior(eq, pose, guess, config_);
    const Eigen::Vector3d delta = -eq.h.ldlt().solve(eq.g);
    pose = Pose2(pose.x + delta.x(), pose.y + delta.y(), wrap_angle(pose.theta + delta.z()));
    if (f >= 1.0 && !point_to_point && delta.head<2>().norm() < 1e-5 && std::abs(delta.z()) < 1e-5)
      break;
  }
  result.pose = pose;
  result.fit = evaluate_match(map, points, pose, config_.inlier_distance);
  if (eq.used >= 3) {
    const double sigma2 = std::max(1e-6, eq.residual2 / std::max(1, eq.used - 3));
    result.covariance = sigma2 * eq.h.inverse();
  }
  return result;
}

namespace {

using MatcherFactory = std::function<std::unique_ptr<ScanMatcher>(const MatchConfig&)>;

const std::map<std::string, MatcherFactory>& matcher_factories() {
  static const std::map<std::string, MatcherFactory> factories = {
      {"icp", [](const MatchConfig& c) { return std::make_unique<PointToLineIcp>(c); }},
      {"icp-pcl", make_pcl_icp},
  };
  return factories;
}

}  // namespace

const std::vector<std::string>& matcher_names() {
  static const std::vector<std::string> names = config::names_of(matcher_factories());
  return names;
}

std::unique_ptr<ScanMatcher> make_matcher(const MatchConfig& config) {
  const auto it = matcher_factories().find(config.matcher);
  if (it == matcher_factories().end()) {
    throw std::invalid_argument("matcher '" + config.matcher + "' is not known (known matchers: " +
                                config::join(matcher_names()) + ")");
  }
  return it->second(config);
}

}  // namespace slamnav::mapper
