#include "gmapping_matcher.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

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

// Whether the mean beam end of cell c (read as `cell`) counts for a beam whose free cell lies
// (fc, fr) cells from its end: occupied, with no cell before it that is known not to be free.
bool counts_as_map_point(PatchGrid::Reader& before_cells, const Cell& c, const HitCell& cell,
                         int fc, int fr, const ShareTest& share) {
  if (!share.occupied(cell)) return false;
  const HitCell* before_cell = before_cells.find({c.col + fc, c.row + fr});
  return before_cell == nullptr || before_cell->visits == 0 || share.free(*before_cell);
}

// Squared distance from `end` to the nearest mean beam end in the kernel around its cell,
// taking only occupied cells with a free cell before them (seen from the sensor's side);
// negative when there is none.
double nearest_mean_d2(const PatchGrid& grid, PatchGrid::Reader& cells,
                       PatchGrid::Reader& before_cells, const Eigen::Vector2d& end,
                       const Eigen::Vector2d& before, int k, const ShareTest& share) {
  const Cell hit = grid.cell_of(end);
  const Cell free = grid.cell_of(before);
  const int fc = free.col - hit.col, fr = free.row - hit.row;
  double best = -1.0;
  const auto consider = [&](const Cell& c, const HitCell& cell) {
    if (!counts_as_map_point(before_cells, c, cell, fc, fr, share)) return;
    const double d2 = (end - grid.mean_of(c, cell)).squaredNorm();
    if (best < 0.0 || d2 < best) best = d2;
  };
  // Most kernels lie in one patch: its cells are then read by offset, with no lookup each.
  constexpr int kLast = PatchGrid::kPatchCells - 1;
  const int in_col = hit.col & kLast, in_row = hit.row & kLast;
  if (in_col >= k && in_col <= kLast - k && in_row >= k && in_row <= kLast - k) {
    const HitCell* patch = cells.patch_cells(hit);
    if (patch == nullptr) return best;
    const HitCell* centre = patch + PatchGrid::cell_slot(hit);
    for (int dr = -k; dr <= k; ++dr) {
      const HitCell* row = centre + dr * PatchGrid::kPatchCells;
      for (int dc = -k; dc <= k; ++dc) consider({hit.col + dc, hit.row + dr}, row[dc]);
    }
    return best;
  }
  for (int dr = -k; dr <= k; ++dr) {
    for (int dc = -k; dc <= k; ++dc) {
      const Cell c{hit.col + dc, hit.row + dr};
      if (const HitCell* cell = cells.find(c)) consider(c, *cell);
    }
  }
  return best;
}

// fit_beams with the share test built once for many poses.
BeamFit fit_with(const PatchGrid& grid, const Pose2& pose, const RangeScan& scan,
                 const GmappingConfig& config, const ShareTest& share) {
  BeamFit fit;
  const double score_k = -0.5 / (config.score_sigma * config.score_sigma);
  const double likelihood_k = -0.5 / (config.likelihood_sigma * config.likelihood_sigma);
  const Eigen::Matrix2d r = pose.rotation();
  const Eigen::Vector2d t = pose.translation();
  PatchGrid::Reader cells(grid), before_cells(grid);
  for (size_t i : scan.scored) {
    const double d2 = nearest_mean_d2(grid, cells, before_cells, r * scan.ends[i] + t,
                                      r * scan.before[i] + t, config.kernel_size, share);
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
  return fit_with(grid, pose, scan, config, ShareTest(config.occupied_share));
}

namespace {

struct TriedFit {
  Pose2 pose;
  BeamFit fit;
};

}  // namespace

Climb hill_climb(const PatchGrid& grid, const Pose2& start, const RangeScan& scan,
                 const GmappingConfig& config) {
  const ShareTest share(config.occupied_share);
  Climb climb{start, fit_with(grid, start, scan, config, share), {}};
  climb.tried.push_back({start, climb.fit.log_likelihood});
  double linear = config.linear_step, angular = config.angular_step;
  // The pose the climb last moved from, and its fit: the step back to it, when it lands on it
  // exactly, is not scored again.
  std::optional<TriedFit> left;
  const auto same = [](const Pose2& a, const Pose2& b) {
    return a.x == b.x && a.y == b.y && a.theta == b.theta;
  };
  int refinement = 0;
  while (refinement < config.refinements) {
    const Pose2 from = climb.pose;
    const BeamFit from_fit = climb.fit;
    const std::array<Pose2, 6> moves = {
        Pose2(from.x + linear, from.y, from.theta),  Pose2(from.x - linear, from.y, from.theta),
        Pose2(from.x, from.y + linear, from.theta),  Pose2(from.x, from.y - linear, from.theta),
        Pose2(from.x, from.y, from.theta + angular), Pose2(from.x, from.y, from.theta - angular)};
    bool improved = false;
    for (const auto& move : moves) {
      const BeamFit fit =
          left && same(move, left->pose) ? left->fit : fit_with(grid, move, scan, config, share);
      climb.tried.push_back({move, fit.log_likelihood});
      if (fit.score > climb.fit.score) {
        climb.fit = fit;
        climb.pose = move;
        improved = true;
      }
    }
    if (improved) {
      left = TriedFit{from, from_fit};
    } else {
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
  const ShareTest share(config.occupied_share);
  Pose2 best = around;
  double best_score = -1.0;
  for (int t = -nt; t <= nt; ++t) {
    for (int j = -nxy; j <= nxy; ++j) {
      for (int i = -nxy; i <= nxy; ++i) {
        const Pose2 p(around.x + i * config.recovery_step_xy,
                      around.y + j * config.recovery_step_xy,
                      around.theta + t * config.recovery_step_theta);
        const double score = fit_with(grid, p, sparse, config, share).score;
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
