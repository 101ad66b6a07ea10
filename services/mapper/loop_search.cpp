#include "loop_search.hpp"

#include <algorithm>
#include <cmath>

namespace slamnav::mapper {
namespace {

// Rotation step so that the farthest point moves by at most one cell (Hess et al. 2016, eq. 7),
// counting points up to kStepReach only: farther ones (open halls) would make the steps, and
// the search, many times finer for points that ICP then refines anyway.
constexpr double kStepReach = 10.0;  // m
double angular_step(const std::vector<Eigen::Vector2d>& points, double resolution) {
  double reach = resolution;
  for (const auto& p : points) reach = std::max(reach, std::min(p.norm(), kStepReach));
  return std::acos(1.0 - resolution * resolution / (2.0 * reach * reach));
}

}  // namespace

SubmapSearchGrid::SubmapSearchGrid(const ScanMap& map, const std::vector<Eigen::Vector2d>& near,
                                   double reach, double resolution, int levels, double sigma)
    : resolution_(resolution) {
  std::vector<const ReferencePoint*> kept;
  for (const auto& r : map.reference())
    if (!r.removed) kept.push_back(&r);
  const Box box = box_near(
      kept, [](const ReferencePoint* r) -> const Eigen::Vector2d& { return r->position; }, near,
      reach);
  const Shape shape = shape_over(box, map.config().nearest_radius, resolution_, levels);
  origin_ = shape.origin;
  cols_ = shape.cols;
  rows_ = shape.rows;
  std::vector<uint8_t> base(static_cast<size_t>(cols_) * rows_, 0);
  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < cols_; ++col) {
      const Eigen::Vector2d centre = origin_ + resolution_ * Eigen::Vector2d(col + 0.5, row + 0.5);
      if (const ReferencePoint* ref = map.nearest(centre)) {
        const double d2 = (ref->position - centre).squaredNorm();
        base[static_cast<size_t>(row) * cols_ + col] =
            static_cast<uint8_t>(std::lround(255.0 * std::exp(-d2 / (2.0 * sigma * sigma))));
      }
    }
  }
  levels_.push_back(std::move(base));
  for (int h = 1; h < std::max(1, levels); ++h) {
    const int s = 1 << (h - 1);
    std::vector<uint8_t> next(levels_.back().size());
    for (int row = 0; row < rows_; ++row) {
      for (int col = 0; col < cols_; ++col) {
        next[static_cast<size_t>(row) * cols_ + col] =
            static_cast<uint8_t>(std::max({at(h - 1, col, row), at(h - 1, col + s, row),
                                           at(h - 1, col, row + s), at(h - 1, col + s, row + s)}));
      }
    }
    levels_.push_back(std::move(next));
  }
}

template <class Points, class Position>
SubmapSearchGrid::Box SubmapSearchGrid::box_near(const Points& points, Position&& position,
                                                 const std::vector<Eigen::Vector2d>& near,
                                                 double reach) {
  Box box;
  const double reach2 = reach * reach;
  for (const auto& point : points) {
    const Eigen::Vector2d& p = position(point);
    const bool close = std::any_of(near.begin(), near.end(), [&](const Eigen::Vector2d& n) {
      return (n - p).squaredNorm() <= reach2;
    });
    if (!close) continue;
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  }
  return box;
}

SubmapSearchGrid::Shape SubmapSearchGrid::shape_over(Box box, double margin, double resolution,
                                                     int levels) {
  if (box.lo.x() > box.hi.x()) box.lo = box.hi = Eigen::Vector2d::Zero();
  // Below the lowest scoring cell, a coarse window starting outside can still reach in: pad by
  // the coarsest window, so that every cell outside the grid truly bounds zero.
  const double pad = (1 << (std::max(1, levels) - 1)) * resolution;
  const Eigen::Vector2d size = box.hi - box.lo;
  Shape s;
  s.origin = box.lo - Eigen::Vector2d(margin + pad, margin + pad);
  s.cols = static_cast<int>(std::ceil((size.x() + 2 * margin + pad) / resolution)) + 1;
  s.rows = static_cast<int>(std::ceil((size.y() + 2 * margin + pad) / resolution)) + 1;
  return s;
}

double SubmapSearchGrid::bytes_over(const std::vector<Eigen::Vector2d>& points,
                                    const std::vector<Eigen::Vector2d>& near, double reach,
                                    double margin, double resolution, int levels) {
  const Box box = box_near(
      points, [](const Eigen::Vector2d& p) -> const Eigen::Vector2d& { return p; }, near, reach);
  const Shape shape = shape_over(box, margin, resolution, levels);
  return static_cast<double>(shape.cols) * shape.rows * std::max(1, levels);
}

int SubmapSearchGrid::at(int level, int col, int row) const {
  if (col < 0 || row < 0 || col >= cols_ || row >= rows_) return 0;
  return levels_[static_cast<size_t>(level)][static_cast<size_t>(row) * cols_ + col];
}

size_t SubmapSearchGrid::memory_bytes() const {
  return levels_.size() * static_cast<size_t>(cols_) * rows_;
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
    const Eigen::Matrix2d rotation = Pose2(0, 0, r.theta).rotation();
    const Eigen::Vector2d t = guess.translation() - origin_;
    r.cells.reserve(points.size());
    for (const auto& p : points) {
      const Eigen::Vector2d c = (rotation * p + t) / resolution_;
      r.cells.emplace_back(static_cast<int>(std::floor(c.x())),
                           static_cast<int>(std::floor(c.y())));
    }
    out.push_back(std::move(r));
  }
  return out;
}

double SubmapSearchGrid::bound(const Rotated& r, int dx, int dy, int level) const {
  long sum = 0;
  for (const auto& c : r.cells) sum += at(level, c.x() + dx, c.y() + dy);
  return r.cells.empty() ? 0.0
                         : static_cast<double>(sum) / (255.0 * static_cast<double>(r.cells.size()));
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
  long sum = 0;
  for (const auto& p : points) {
    const Eigen::Vector2d c = (pose.transform(p) - origin_) / resolution_;
    sum += at(0, static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y())));
  }
  return points.empty() ? 0.0
                        : static_cast<double>(sum) / (255.0 * static_cast<double>(points.size()));
}

}  // namespace slamnav::mapper
