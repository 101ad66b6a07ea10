#include "scan_map.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace slamnav::mapper {

ScanMap::ScanMap(const MapConfig& config)
    : config_(config),
      nearest_reach_cells_(nearest_reach_cells(config)),
      normal_reach_cells_(static_cast<int>(std::ceil(config.normal_radius / config.resolution))) {
  if (config.storage == "dense") {
    const int size = static_cast<int>(std::ceil(config.dense_size / config.resolution));
    store_ = std::make_unique<DenseCellStore>(-size / 2, -size / 2, size);
  } else {
    store_ = std::make_unique<SparseCellStore>(block_cells(config));
  }
}

int ScanMap::block_cells(const MapConfig& config) {
  return std::max(1, static_cast<int>(std::lround(1.0 / config.resolution)));
}

int ScanMap::nearest_reach_cells(const MapConfig& config) {
  return static_cast<int>(std::ceil(config.nearest_radius / config.resolution));
}

ScanMap::ScanMap(const ScanMap& other)
    : config_(other.config_),
      store_(other.store_->clone()),
      reference_(other.reference_),
      dirty_normals_(other.dirty_normals_),
      alone_checks_(other.alone_checks_),
      removed_count_(other.removed_count_),
      reference_version_(other.reference_version_),
      nearest_reach_cells_(other.nearest_reach_cells_),
      normal_reach_cells_(other.normal_reach_cells_) {}

ScanMap& ScanMap::operator=(const ScanMap& other) {
  if (this != &other) *this = ScanMap(other);
  return *this;
}

// Coordinates beyond kFarthestCell cells (27 000 km at 5 cm) are clamped there: no map reaches
// that far, and the cast of a larger (or NaN) value to int would be undefined.
Cell ScanMap::cell_of(const Eigen::Vector2d& p) const {
  const auto index = [&](double v) {
    const double c = std::floor(v / config_.resolution);
    if (!(std::abs(c) <= kFarthestCell)) return c < 0.0 ? -kFarthestCell : kFarthestCell;
    return static_cast<int>(c);
  };
  return {index(p.x()), index(p.y())};
}

bool ScanMap::beyond_any_map(const Cell& c) {
  return std::abs(int64_t{c.col}) >= kFarthestCell || std::abs(int64_t{c.row}) >= kFarthestCell;
}

void ScanMap::integrate(const Eigen::Vector2d& sensor_origin,
                        const std::vector<Eigen::Vector2d>& points, bool add_reference) {
  const Cell origin = cell_of(sensor_origin);
  if (beyond_any_map(origin)) return;
  mark_traversed(sensor_origin);
  const auto hit = static_cast<float>(config_.log_odds_hit);
  const auto most = static_cast<float>(config_.log_odds_max);
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& p = points[i];
    const Cell end = cell_of(p);
    if (beyond_any_map(end)) continue;
    if (config_.ray_clearing) {
      clear_along(sensor_origin, p, origin, end,
                  config_.keep_grazed_walls ? grazing_reach(sensor_origin, points, i) : 0.0);
    }
    MapCell* cell = store_->get(end);
    if (cell == nullptr) continue;  // outside a dense window
    if (cell->hits < UINT16_MAX) ++cell->hits;
    cell->log_odds = std::min(most, cell->log_odds + hit);
    if (!add_reference) continue;
    const bool has_point =
        cell->own_point >= 0 && !reference_[static_cast<size_t>(cell->own_point)].removed;
    if (!has_point && cell->log_odds > 0.0f) add_reference_point(end, *cell, p);
  }
}

void ScanMap::mark_traversed(const Eigen::Vector2d& sensor_origin) {
  const double r = config_.traversed_radius;
  if (r <= 0.0) return;
  const Cell lo = cell_of(sensor_origin - Eigen::Vector2d(r, r));
  const Cell hi = cell_of(sensor_origin + Eigen::Vector2d(r, r));
  for (int row = lo.row; row <= hi.row; ++row) {
    for (int col = lo.col; col <= hi.col; ++col) {
      if ((center_of({col, row}) - sensor_origin).norm() > r) continue;
      if (MapCell* m = store_->get({col, row})) m->traversed = true;
    }
  }
}

// How far before its end a beam runs within 1.5 cells of the surface it hits: the surface's
// direction from the neighbouring points of the scan. A beam meeting a wall at a grazing
// angle passes through that wall's own cells on its way; clearing them eroded corridor walls.
double ScanMap::grazing_reach(const Eigen::Vector2d& origin,
                              const std::vector<Eigen::Vector2d>& points, size_t i) const {
  if (i == 0 || i + 1 >= points.size()) return 0.0;
  const Eigen::Vector2d& p = points[i];
  const Eigen::Vector2d along = points[i + 1] - points[i - 1];
  const Eigen::Vector2d beam = p - origin;
  const double length = beam.norm();
  if (length < 1e-9) return 0.0;
  // Neighbours on the same surface: at a grazing angle they lie far apart along it (up to
  // half the range), but p lies on the line between them.
  const double gap = std::max(4.0 * config_.resolution, 0.5 * length);
  if ((points[i + 1] - p).norm() > gap || (points[i - 1] - p).norm() > gap || along.norm() < 1e-9)
    return 0.0;
  const Eigen::Vector2d to_p = p - points[i - 1];
  if (std::abs(along.x() * to_p.y() - along.y() * to_p.x()) / along.norm() >
      1.5 * config_.resolution)
    return 0.0;
  // The sine of the angle between the beam and the surface.
  const double sine =
      std::abs(beam.x() * along.y() - beam.y() * along.x()) / (length * along.norm());
  return std::min(length, 1.5 * config_.resolution / std::max(sine, 1e-3));
}

// Bresenham from `from` to `to` (the cells of the beam a -> b), leaving out `to` (the beam's
// end), the cells within `keep` metres of it, cells whose centre lies farther than
// `clear_cell_core` cells from the beam (a beam clipping a cell's corner, e.g. a door jamb's
// end, says little about what fills the cell) and, with keep_grazed_walls, cells whose own
// wall surface the beam runs nearly along.
void ScanMap::clear_along(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Cell& from,
                          const Cell& to, double keep) {
  const double keep_cells2 = keep * keep / (config_.resolution * config_.resolution);
  const Eigen::Vector2d ab = b - a;
  const double ab_norm = ab.norm();
  const double core = config_.clear_cell_core * config_.resolution;
  const bool all_cells = config_.clear_cell_core >= 0.5 || ab_norm < 1e-9;
  const Eigen::Vector2d direction =
      ab_norm < 1e-9 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(ab / ab_norm);
  walk_line(from, to, [&](const Cell& cell) {
    const double ex = to.col - cell.col, ey = to.row - cell.row;
    if (ex * ex + ey * ey <= keep_cells2) return false;  // the rest runs along its surface
    // The centre's distance from the beam only when the core test needs it: this runs for
    // every cell of every beam.
    const auto beam_distance = [&] {
      const Eigen::Vector2d centre = center_of(cell) - a;
      return std::abs(ab.x() * centre.y() - ab.y() * centre.x()) / ab_norm;
    };
    const bool crossed = all_cells || beam_distance() <= core;
    MapCell* c = crossed ? store_->get(cell) : nullptr;
    if (c == nullptr) return true;
    if (!(config_.keep_grazed_walls && !c->traversed && runs_along_own_surface(*c, direction)))
      lower_evidence(*c);
    return true;
  });
}

// A beam at less than about 14 degrees to the wall surface a cell holds (its reference point's
// normal) stays within a cell of that surface for 20 cm or more, so a few centimetres of pose
// error across the wall put it on either side: that it passed says nothing about the wall. A
// beam across the surface still clears it (what moved away), as do points with no line normal.
bool ScanMap::runs_along_own_surface(const MapCell& cell,
                                     const Eigen::Vector2d& beam_direction) const {
  constexpr double kGrazedSurfaceSine = 0.25;
  if (cell.own_point < 0) return false;
  const ReferencePoint& point = reference_[static_cast<size_t>(cell.own_point)];
  if (point.removed || point.alone || point.normal.isZero()) return false;
  return std::abs(beam_direction.dot(point.normal)) < kGrazedSurfaceSine;
}

void ScanMap::lower_evidence(MapCell& cell) {
  const auto floor = static_cast<float>(config_.log_odds_min);
  cell.log_odds = std::max(floor, cell.log_odds + static_cast<float>(config_.log_odds_miss));
  // Seen surely free: the hits before say nothing of what comes next. Counted over the cell's
  // whole life, they let a person passing later make it an obstacle within three scans.
  if (cell.log_odds <= floor) cell.hits = 0;
  if (cell.log_odds >= 0.0f || cell.own_point < 0) return;
  ReferencePoint& point = reference_[static_cast<size_t>(cell.own_point)];
  if (point.removed) return;
  point.removed = true;  // something that was here has moved away
  ++removed_count_;
  ++reference_version_;
  // Only kept grazed walls ask whether a point still lies on a line.
  if (config_.keep_grazed_walls) check_alone_near(cell_of(point.position));
}

template <class F>
void ScanMap::for_each_point_near(const Cell& cell, F&& f) {
  const int n = normal_reach_cells_;
  std::vector<const MapCell*> row(static_cast<size_t>(2 * n + 1));
  for (int dr = -n; dr <= n; ++dr) {
    store_->find_row(cell.row + dr, cell.col - n, cell.col + n, row.data());
    for (const MapCell* m : row)
      if (m != nullptr && m->own_point >= 0) f(m->own_point);
  }
}

void ScanMap::check_alone_near(const Cell& cell) {
  for_each_point_near(cell, [&](int32_t i) {
    ReferencePoint& q = reference_[static_cast<size_t>(i)];
    if (q.removed || q.alone_dirty) return;
    q.alone_dirty = true;
    alone_checks_.push_back(i);
  });
}

void ScanMap::add_reference_point(const Cell& cell, MapCell& map_cell, const Eigen::Vector2d& p) {
  const auto index = static_cast<int32_t>(reference_.size());
  reference_.push_back({p});
  map_cell.own_point = index;  // store cells never move: blocks are held by pointer
  ++reference_version_;
  const double reach2 = config_.nearest_radius * config_.nearest_radius;
  const int r = nearest_reach_cells_;
  const auto width = static_cast<size_t>(2 * r + 1);
  std::vector<double> d2(width);
  std::vector<MapCell*> row(width);
  for (int dr = -r; dr <= r; ++dr) {
    // The row's cells within reach are one run: the distance grows either side of p.
    int lo = r + 1, hi = -r - 1;
    for (int dc = -r; dc <= r; ++dc) {
      d2[static_cast<size_t>(dc + r)] =
          (center_of({cell.col + dc, cell.row + dr}) - p).squaredNorm();
      if (d2[static_cast<size_t>(dc + r)] > reach2) continue;
      lo = std::min(lo, dc);
      hi = dc;
    }
    if (lo > hi) continue;
    store_->get_row(cell.row + dr, cell.col + lo, cell.col + hi, row.data());
    for (int dc = lo; dc <= hi; ++dc) {
      MapCell* m = row[static_cast<size_t>(dc - lo)];
      const double d = d2[static_cast<size_t>(dc + r)];
      if (m == nullptr) continue;
      const bool replace = m->nearest < 0 || d < m->nearest_d2 ||
                           reference_[static_cast<size_t>(m->nearest)].removed;
      if (replace) {
        m->nearest = index;
        m->nearest_d2 = static_cast<float>(d);
      }
    }
  }
  for_each_point_near(cell, [&](int32_t i) {
    ReferencePoint& q = reference_[static_cast<size_t>(i)];
    if (q.normal_dirty && i != index) return;  // already queued
    q.normal_dirty = true;
    dirty_normals_.push_back(i);
  });
}

const ReferencePoint* ScanMap::nearest(const Eigen::Vector2d& p) const {
  const MapCell* c = store_->find(cell_of(p));
  if (c == nullptr || c->nearest < 0) return nullptr;
  const ReferencePoint& r = reference_[static_cast<size_t>(c->nearest)];
  return r.removed ? nullptr : &r;
}

void ScanMap::refresh_normals() {
  for (const int32_t i : dirty_normals_) {
    ReferencePoint& p = reference_[static_cast<size_t>(i)];
    if (!p.normal_dirty) continue;
    compute_normal(p);
    p.normal_dirty = false;
    p.alone = false;
  }
  dirty_normals_.clear();
  for (const int32_t i : alone_checks_) {
    ReferencePoint& p = reference_[static_cast<size_t>(i)];
    if (!p.alone_dirty) continue;
    p.alone = line_normal(p).isZero();
    p.alone_dirty = false;
  }
  alone_checks_.clear();
}

void ScanMap::compute_normal(ReferencePoint& point) const {
  point.normal = line_normal(point);
}

// The normal of the line through the neighbours (principal axes of their scatter); zero with
// too few of them or no line.
Eigen::Vector2d ScanMap::line_normal(const ReferencePoint& point) const {
  const Cell center = cell_of(point.position);
  const double reach2 = config_.normal_radius * config_.normal_radius;
  const int n = normal_reach_cells_;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
  int count = 0;
  std::vector<const MapCell*> row(static_cast<size_t>(2 * n + 1));
  for (int dr = -n; dr <= n; ++dr) {
    store_->find_row(center.row + dr, center.col - n, center.col + n, row.data());
    for (const MapCell* m : row) {
      if (m == nullptr || m->own_point < 0) continue;
      const ReferencePoint& q = reference_[static_cast<size_t>(m->own_point)];
      if (q.removed || (q.position - point.position).squaredNorm() > reach2) continue;
      sum += q.position;
      outer += q.position * q.position.transpose();
      ++count;
    }
  }
  if (count < 3) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d mean = sum / count;
  const Eigen::Matrix2d cov = outer / count - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  // A blob (both axes alike) has no line direction to trust.
  if (eig.eigenvalues()(0) > 0.3 * eig.eigenvalues()(1)) return Eigen::Vector2d::Zero();
  return eig.eigenvectors().col(0).normalized();
}

bool ScanMap::is_obstacle(const MapCell& cell) const {
  if (cell.hits < config_.obstacle_hits) return false;
  return !config_.ray_clearing || cell.log_odds > 0.0f;
}

std::string window_too_large(const CellBounds& b) {
  return "the map's cells span " + std::to_string(int64_t{b.max_col} - b.min_col + 1) + " x " +
         std::to_string(int64_t{b.max_row} - b.min_row + 1) + " cells, more than the " +
         std::to_string(ScanMap::kMaxWindowCells) + " one drawn map may hold";
}

OccupancyMap ScanMap::visual_map(int margin) const {
  // Over the cells with evidence (the nearest field's cells reach further and hold none).
  CellBounds b;
  store_->for_each([&](const Cell& c, const MapCell& m) {
    if (m.hits > 0 || m.log_odds != 0.0f) b.include(c);
  });
  if (b.empty())
    return OccupancyMap(GridGeometry(config_.resolution, {0.0, 0.0}, 1, 1), kCellUnknown);
  if (b.window_cells(margin) > kMaxWindowCells) throw std::runtime_error(window_too_large(b));
  const Cell first{b.min_col - margin, b.min_row - margin};
  const GridGeometry geometry(
      config_.resolution, {first.col * config_.resolution, first.row * config_.resolution},
      b.max_col - b.min_col + 1 + 2 * margin, b.max_row - b.min_row + 1 + 2 * margin);
  OccupancyMap map(geometry, kCellUnknown);
  store_->for_each([&](const Cell& c, const MapCell& m) {
    const Cell local{c.col - first.col, c.row - first.row};
    if (!geometry.contains(local)) return;  // a block's cells that were never written
    uint8_t value = kCellUnknown;
    if (is_obstacle(m)) {
      value = kCellOccupied;
    } else if (config_.ray_clearing && m.log_odds < 0.0f) {
      value = kCellFree;
    } else if (m.hits > 0) {
      value = static_cast<uint8_t>(std::min(99, 100 * m.hits / config_.obstacle_hits));
    }
    map.at(local) = value;
  });
  return map;
}

OccupancyMap ScanMap::pathing_map(int margin) const {
  OccupancyMap map = visual_map(margin);
  const GridGeometry& g = map.geometry();
  cv::Mat not_obstacle(g.height(), g.width(), CV_8U);
  for (size_t i = 0; i < g.cell_count(); ++i)
    not_obstacle.data[i] = map[i] == kCellOccupied ? 0 : 1;
  cv::Mat distance;
  cv::distanceTransform(not_obstacle, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const auto reach = static_cast<float>(config_.robot_radius / config_.resolution + 1e-6);
  const auto* d = distance.ptr<float>();
  for (size_t i = 0; i < g.cell_count(); ++i) {
    if (d[i] <= reach) {
      map[i] = kCellOccupied;
    } else if (map[i] != kCellUnknown) {
      map[i] = kCellFree;
    }
  }
  return map;
}

size_t ScanMap::memory_bytes() const {
  return store_->memory_bytes() + reference_.capacity() * sizeof(ReferencePoint) +
         (dirty_normals_.capacity() + alone_checks_.capacity()) * sizeof(int32_t);
}

}  // namespace slamnav::mapper
