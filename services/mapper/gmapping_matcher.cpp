#include "gmapping_matcher.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>

namespace slamnav::mapper {

RangeScan make_range_scan(const Eigen::Vector2d& sensor, const std::vector<Eigen::Vector2d>& points,
                          double resolution, const GmappingConfig& config) {
  RangeScan scan;
  scan.sensor = sensor;
  // GMapping's free cell: sqrt(2) cells back along the beam, out of the end's own cell.
  const double back = std::sqrt(2.0) * resolution;
  for (const auto& p : points) {
    const Eigen::Vector2d beam = p - sensor;
    const double range = beam.norm();
    if (range < 1e-6) continue;
    if (range > config.update_range) {
      scan.far_beams.push_back(sensor + beam * (config.update_range / range));
      continue;
    }
    if (scan.ends.size() % static_cast<size_t>(config.match_beam_step) == 0)
      scan.scored.push_back(scan.ends.size());
    scan.ends.push_back(p);
    scan.before.push_back(p - beam * (std::min(back, range) / range));
  }
  return scan;
}

namespace {

// Squared distance from `end` to the nearest mean beam end in the kernel around its cell,
// taking only occupied cells with a free cell before them (seen from the sensor's side, the
// free cell's offset from the end applied to each); negative when there is none. The cells are
// found row by row from the patches' occupancy bits (kernel_size <= 10: rows of <= 21 cells).
double nearest_mean_d2(const PatchGrid& grid, PatchGrid::Reader& cells,
                       PatchGrid::Reader& before_cells, const Eigen::Vector2d& end,
                       const Eigen::Vector2d& before, int k) {
  const Cell hit = grid.cell_of(end);
  const Cell free = grid.cell_of(before);
  const int fc = free.col - hit.col, fr = free.row - hit.row;
  const int width = 2 * k + 1, first_col = hit.col - k;
  double best = -1.0;
  for (int row = hit.row - k; row <= hit.row + k; ++row) {
    uint32_t points = cells.occupied_bits(row, first_col, width) &
                      ~before_cells.not_free_bits(row + fr, first_col + fc, width);
    while (points != 0) {
      const Cell c{first_col + __builtin_ctz(points), row};
      points &= points - 1u;
      const double d2 = (end - grid.mean_of(c, *cells.find(c))).squaredNorm();
      if (best < 0.0 || d2 < best) best = d2;
    }
  }
  return best;
}

BeamFit fit_with(const PatchGrid& grid, const Pose2& pose, const RangeScan& scan,
                 const GmappingConfig& config) {
  BeamFit fit;
  const double score_k = -0.5 / (config.score_sigma * config.score_sigma);
  const double likelihood_k = -0.5 / (config.likelihood_sigma * config.likelihood_sigma);
  const Eigen::Matrix2d r = pose.rotation();
  const Eigen::Vector2d t = pose.translation();
  PatchGrid::Reader cells(grid), before_cells(grid);
  for (size_t i : scan.scored) {
    const double d2 = nearest_mean_d2(grid, cells, before_cells, r * scan.ends[i] + t,
                                      r * scan.before[i] + t, config.kernel_size);
    ++fit.beams;
    if (d2 < 0.0) {
      fit.log_likelihood += config.miss_log_likelihood;
      continue;
    }
    ++fit.hits;
    fit.score += std::exp(score_k * d2);
    fit.log_likelihood += likelihood_k * d2;
  }
  return fit;
}

}  // namespace

BeamFit fit_beams(const PatchGrid& grid, const Pose2& pose, const RangeScan& scan,
                  const GmappingConfig& config) {
  return fit_with(grid, pose, scan, config);
}

namespace {

// The fits the climb has scored, by pose: a move that lands exactly on a pose scored before (the
// step back to the pose it just left, a corner it went round) is not scored again.
class ScoredPoses {
 public:
  const BeamFit* find(const Pose2& p) const {
    for (const auto& [pose, fit] : scored_) {
      if (pose.x == p.x && pose.y == p.y && pose.theta == p.theta) return &fit;
    }
    return nullptr;
  }
  void add(const Pose2& p, const BeamFit& fit) { scored_.emplace_back(p, fit); }

 private:
  std::vector<std::pair<Pose2, BeamFit>> scored_;
};

}  // namespace

Climb hill_climb(const PatchGrid& grid, const Pose2& start, const RangeScan& scan,
                 const GmappingConfig& config) {
  Climb climb{start, fit_with(grid, start, scan, config), {}};
  climb.tried.push_back({start, climb.fit.log_likelihood});
  ScoredPoses scored;
  scored.add(start, climb.fit);
  double linear = config.linear_step, angular = config.angular_step;
  int refinement = 0;
  while (refinement < config.refinements) {
    const Pose2 from = climb.pose;
    const std::array<Pose2, 6> moves = {
        Pose2(from.x + linear, from.y, from.theta),  Pose2(from.x - linear, from.y, from.theta),
        Pose2(from.x, from.y + linear, from.theta),  Pose2(from.x, from.y - linear, from.theta),
        Pose2(from.x, from.y, from.theta + angular), Pose2(from.x, from.y, from.theta - angular)};
    bool improved = false;
    for (const auto& move : moves) {
      const BeamFit* known = scored.find(move);
      const BeamFit fit = known ? *known : fit_with(grid, move, scan, config);
      if (!known) scored.add(move, fit);
      climb.tried.push_back({move, fit.log_likelihood});
      if (fit.score > climb.fit.score) {
        climb.fit = fit;
        climb.pose = move;
        improved = true;
      }
    }
    if (!improved) {
      ++refinement;
      linear *= 0.5;
      angular *= 0.5;
    }
  }
  return climb;
}

namespace {

// The start of the recovery grid whose beams (every recovery_beam_step-th) score best.
Pose2 best_start(const PatchGrid& grid, const Pose2& around, const RangeScan& scan,
                 const GmappingConfig& config) {
  RangeScan sparse = scan;
  sparse.scored.clear();
  for (size_t k = 0; k < scan.scored.size(); k += static_cast<size_t>(config.recovery_beam_step))
    sparse.scored.push_back(scan.scored[k]);
  const int nxy = static_cast<int>(config.recovery_window_xy / config.recovery_step_xy);
  const int nt = static_cast<int>(config.recovery_window_theta / config.recovery_step_theta);
  Pose2 best = around;
  double best_score = -1.0;
  for (int t = -nt; t <= nt; ++t) {
    for (int j = -nxy; j <= nxy; ++j) {
      for (int i = -nxy; i <= nxy; ++i) {
        const Pose2 p(around.x + i * config.recovery_step_xy,
                      around.y + j * config.recovery_step_xy,
                      around.theta + t * config.recovery_step_theta);
        const double score = fit_with(grid, p, sparse, config).score;
        if (score > best_score) {
          best_score = score;
          best = p;
        }
      }
    }
  }
  return best;
}

}  // namespace

Climb climb_with_recovery(const PatchGrid& grid, const Pose2& start, const RangeScan& scan,
                          const GmappingConfig& config) {
  Climb climb = hill_climb(grid, start, scan, config);
  if (!config.recovery || climb.fit.hits >= config.recovery_share * climb.fit.beams) return climb;
  Climb again = hill_climb(grid, best_start(grid, start, scan, config), scan, config);
  return again.fit.score > climb.fit.score ? again : climb;
}

Proposal improved_proposal(const Climb& climb, const Pose2& from, const Pose2& predicted,
                           const Eigen::Vector3d& motion_sigma, const GmappingConfig& config) {
  const Pose2& best = climb.pose;
  const Pose2 step = between(from, predicted);
  // Offsets from the best pose, so angles average without wrapping.
  std::vector<std::pair<Eigen::Vector3d, double>> samples;  // offset, log weight
  double top = -INFINITY;
  for (const auto& t : climb.tried) {
    const Eigen::Vector3d offset(t.pose.x - best.x, t.pose.y - best.y,
                                 wrap_angle(t.pose.theta - best.theta));
    if (std::abs(offset.x()) > config.proposal_window_xy ||
        std::abs(offset.y()) > config.proposal_window_xy ||
        std::abs(offset.z()) > config.proposal_window_theta)
      continue;
    const Pose2 moved = between(from, t.pose);
    const Eigen::Vector3d motion_error(moved.x - step.x, moved.y - step.y,
                                       wrap_angle(moved.theta - step.theta));
    const double log_motion = -0.5 * motion_error.cwiseQuotient(motion_sigma).squaredNorm();
    samples.emplace_back(offset, t.log_likelihood + log_motion);
    top = std::max(top, samples.back().second);
  }
  Proposal proposal;
  double sum = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (auto& [offset, w] : samples) {
    w = std::exp(w - top);
    sum += w;
    mean += w * offset;
  }
  mean /= sum;
  for (const auto& [offset, w] : samples) {
    const Eigen::Vector3d d = offset - mean;
    proposal.covariance += (w / sum) * d * d.transpose();
  }
  proposal.mean = Pose2(best.x + mean.x(), best.y + mean.y(), best.theta + mean.z());
  proposal.log_weight = top + std::log(sum / static_cast<double>(samples.size()));
  return proposal;
}

bool register_scan(PatchGrid& grid, const Pose2& pose, const RangeScan& scan) {
  const Eigen::Vector2d sensor = pose.transform(scan.sensor);
  const Cell from = grid.cell_of(sensor);
  if (!grid.can_hold(from)) return false;
  PatchGrid::Writer cells(grid);
  const auto visit = [&cells](const Cell& c) {
    cells.visit(c);
    return true;
  };
  for (const auto& end : scan.ends) {
    const Eigen::Vector2d p = pose.transform(end);
    const Cell to = grid.cell_of(p);
    walk_line(from, to, visit);
    cells.hit(to, p);
  }
  for (const auto& end : scan.far_beams) {
    const Cell to = grid.cell_of(pose.transform(end));
    walk_line(from, to, visit);
    cells.visit(to);
  }
  return true;
}

}  // namespace slamnav::mapper
