#include "loop_search.hpp"

#include <algorithm>
#include <cmath>

namespace slamnav::mapper {
namespace {

// Rotation step so that the farthest point moves by at most one cell (Hess et al. 2016, eq. 7).
double angular_step(const std::vector<Eigen::Vector2d>& points, double resolution) {
  double reach = resolution;
  for (const auto& p : points) reach = std::max(reach, p.norm());
  return std::acos(1.0 - resolution * resolution / (2.0 * reach * reach));
}

}  // namespace

SubmapSearchGrid::SubmapSearchGrid(const ScanMap& map, int levels, double sigma)
    : resolution_(map.resolution()) {
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& r : map.reference()) {
    if (r.removed) continue;
    lo = lo.cwiseMin(r.position);
    hi = hi.cwiseMax(r.position);
  }
  if (lo.x() > hi.x()) lo = hi = Eigen::Vector2d::Zero();
  // Below the lowest scoring cell, a coarse window starting outside can still reach in: pad by
  // the coarsest window, so that every cell outside the grid truly bounds zero.
  const double margin = map.config().nearest_radius;
  const double pad = (1 << (std::max(1, levels) - 1)) * resolution_;
  origin_ = lo - Eigen::Vector2d(margin + pad, margin + pad);
  cols_ = static_cast<int>(std::ceil((hi.x() - lo.x() + 2 * margin + pad) / resolution_)) + 1;
  rows_ = static_cast<int>(std::ceil((hi.y() - lo.y() + 2 * margin + pad) / resolution_)) + 1;
  std::vector<float> base(static_cast<size_t>(cols_) * rows_, 0.0f);
  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < cols_; ++col) {
      const Eigen::Vector2d centre = origin_ + resolution_ * Eigen::Vector2d(col + 0.5, row + 0.5);
      if (const ReferencePoint* ref = map.nearest(centre)) {
        const double d2 = (ref->position - centre).squaredNorm();
        base[static_cast<size_t>(row) * cols_ + col] =
            static_cast<float>(std::exp(-d2 / (2.0 * sigma * sigma)));
      }
    }
  }
  levels_.push_back(std::move(base));
  for (int h = 1; h < std::max(1, levels); ++h) {
    const int s = 1 << (h - 1);
    std::vector<float> next(levels_.back().size());
    for (int row = 0; row < rows_; ++row) {
      for (int col = 0; col < cols_; ++col) {
        next[static_cast<size_t>(row) * cols_ + col] =
            std::max({at(h - 1, col, row), at(h - 1, col + s, row), at(h - 1, col, row + s),
                      at(h - 1, col + s, row + s)});
      }
    }
    levels_.push_back(std::move(next));
  }
}

float SubmapSearchGrid::at(int level, int col, int row) const {
  if (col < 0 || row < 0 || col >= cols_ || row >= rows_) return 0.0f;
  return levels_[static_cast<size_t>(level)][static_cast<size_t>(row) * cols_ + col];
}

size_t SubmapSearchGrid::memory_bytes() const {
  return levels_.size() * static_cast<size_t>(cols_) * rows_ * sizeof(float);
}

std::vector<SubmapSearchGrid::Rotated> SubmapSearchGrid::rotations(
    const std::vector<Eigen::Vector2d>& points, const Pose2& guess,
    const LoopSearchWindow& window) const {
  const double step = angular_step(points, resolution_);
  const int n = static_cast<int>(std::ceil(window.theta / step));
  std::vector<Rotated> out;
  for (int k = -n; k <= n; ++k) {
    Rotated r;
    r.theta = wrap_angle(guess.theta + k * step);
    const Pose2 at_guess(guess.x, guess.y, r.theta);
    for (const auto& p : points) {
      const Eigen::Vector2d c = (at_guess.transform(p) - origin_) / resolution_;
      r.cells.emplace_back(static_cast<int>(std::floor(c.x())),
                           static_cast<int>(std::floor(c.y())));
    }
    out.push_back(std::move(r));
  }
  return out;
}

double SubmapSearchGrid::bound(const Rotated& r, int dx, int dy, int level) const {
  double sum = 0.0;
  for (const auto& c : r.cells) sum += at(level, c.x() + dx, c.y() + dy);
  return r.cells.empty() ? 0.0 : sum / static_cast<double>(r.cells.size());
}

void SubmapSearchGrid::descend(const std::vector<Rotated>& rotated, const Candidate& c,
                               int window_cells, Candidate& best) const {
  if (c.level == 0) {
    if (c.bound > best.bound) best = c;
    return;
  }
  const int s = 1 << (c.level - 1);
  std::vector<Candidate> children;
  for (int oy : {0, s}) {
    for (int ox : {0, s}) {
      if (c.dx + ox > window_cells || c.dy + oy > window_cells) continue;
      Candidate child{c.rotation, c.dx + ox, c.dy + oy, c.level - 1, 0.0};
      child.bound =
          bound(rotated[static_cast<size_t>(c.rotation)], child.dx, child.dy, child.level);
      children.push_back(child);
    }
  }
  std::sort(children.begin(), children.end(),
            [](const Candidate& a, const Candidate& b) { return a.bound > b.bound; });
  for (const auto& child : children) {
    if (child.bound <= best.bound) break;
    descend(rotated, child, window_cells, best);
  }
}

LoopMatch SubmapSearchGrid::search(const std::vector<Eigen::Vector2d>& points, const Pose2& guess,
                                   const LoopSearchWindow& window, double min_score) const {
  const auto rotated = rotations(points, guess, window);
  const int w = static_cast<int>(std::ceil(window.xy / resolution_));
  const int top = static_cast<int>(levels_.size()) - 1;
  std::vector<Candidate> candidates;
  for (size_t k = 0; k < rotated.size(); ++k) {
    for (int dy = -w; dy <= w; dy += 1 << top) {
      for (int dx = -w; dx <= w; dx += 1 << top) {
        Candidate c{static_cast<int>(k), dx, dy, top, 0.0};
        c.bound = bound(rotated[k], dx, dy, top);
        candidates.push_back(c);
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.bound > b.bound; });
  Candidate best{0, 0, 0, 0, min_score - 1e-12};
  for (const auto& c : candidates) {
    if (c.bound <= best.bound) break;
    descend(rotated, c, w, best);
  }
  LoopMatch m;
  m.found = best.bound >= min_score;
  if (!m.found) return m;
  m.score = best.bound;
  m.pose = Pose2(guess.x + best.dx * resolution_, guess.y + best.dy * resolution_,
                 rotated[static_cast<size_t>(best.rotation)].theta);
  return m;
}

LoopMatch SubmapSearchGrid::search_exhaustively(const std::vector<Eigen::Vector2d>& points,
                                                const Pose2& guess,
                                                const LoopSearchWindow& window) const {
  const auto rotated = rotations(points, guess, window);
  const int w = static_cast<int>(std::ceil(window.xy / resolution_));
  LoopMatch m;
  for (const auto& r : rotated) {
    for (int dy = -w; dy <= w; ++dy) {
      for (int dx = -w; dx <= w; ++dx) {
        const double s = bound(r, dx, dy, 0);
        if (s > m.score) {
          m.score = s;
          m.pose = Pose2(guess.x + dx * resolution_, guess.y + dy * resolution_, r.theta);
          m.found = true;
        }
      }
    }
  }
  return m;
}

double SubmapSearchGrid::score(const std::vector<Eigen::Vector2d>& points,
                               const Pose2& pose) const {
  double sum = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector2d c = (pose.transform(p) - origin_) / resolution_;
    sum += at(0, static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y())));
  }
  return points.empty() ? 0.0 : sum / static_cast<double>(points.size());
}

}  // namespace slamnav::mapper
