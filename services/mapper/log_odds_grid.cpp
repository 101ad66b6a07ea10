#include "log_odds_grid.hpp"

#include <algorithm>
#include <cmath>

namespace slamnav::mapper {
namespace {

// Cells added around what a scan needs when the grid grows, so it grows rarely.
constexpr int kGrowMarginCells = 128;

}  // namespace

LogOddsGrid::LogOddsGrid(double resolution) : resolution_(resolution) {}

LogOddsGrid::Sample LogOddsGrid::sample(const Eigen::Vector2d& p) const {
  // Cell centres are the sample points: shift by half a cell so they fall on integers.
  const Eigen::Vector2d u = geometry_.to_cell_units(p) - Eigen::Vector2d(0.5, 0.5);
  Sample s;
  if (cells_.empty() || !(u.x() >= 0.0 && u.y() >= 0.0 && u.x() < geometry_.width() - 1 &&
                          u.y() < geometry_.height() - 1))
    return s;
  const int c = static_cast<int>(u.x());
  const int r = static_cast<int>(u.y());
  const double fx = u.x() - c;
  const double fy = u.y() - r;
  const size_t i00 = geometry_.index({c, r});
  const size_t w = static_cast<size_t>(geometry_.width());
  const double m00 = cells_[i00].probability;
  const double m10 = cells_[i00 + 1].probability;
  const double m01 = cells_[i00 + w].probability;
  const double m11 = cells_[i00 + w + 1].probability;
  s.value = (1 - fy) * ((1 - fx) * m00 + fx * m10) + fy * ((1 - fx) * m01 + fx * m11);
  s.gradient = Eigen::Vector2d((1 - fy) * (m10 - m00) + fy * (m11 - m01),
                               (1 - fx) * (m01 - m00) + fx * (m11 - m10)) /
               geometry_.resolution();
  return s;
}

double LogOddsGrid::probability(const Cell& cell) const {
  return !cells_.empty() && geometry_.contains(cell) ? cells_[geometry_.index(cell)].probability
                                                     : 0.5;
}

bool LogOddsGrid::cover(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const double res = resolution_;
  // Cell indices counted from the world origin; a box this far out cannot be held anyway.
  const double limit = static_cast<double>(kMaxCells);
  if ((lo / res).cwiseAbs().maxCoeff() > limit || (hi / res).cwiseAbs().maxCoeff() > limit)
    return false;
  const auto index = [res](double v) { return static_cast<long>(std::floor(v / res)); };
  long col0 = index(lo.x()), row0 = index(lo.y()), col1 = index(hi.x()) + 1,
       row1 = index(hi.y()) + 1;
  if (!cells_.empty()) {
    const long c0 = std::lround(geometry_.origin().x() / res);
    const long r0 = std::lround(geometry_.origin().y() / res);
    if (col0 >= c0 && row0 >= r0 && col1 <= c0 + geometry_.width() &&
        row1 <= r0 + geometry_.height())
      return true;
    col0 = std::min(col0 - kGrowMarginCells, c0);
    row0 = std::min(row0 - kGrowMarginCells, r0);
    col1 = std::max(col1 + kGrowMarginCells, c0 + geometry_.width());
    row1 = std::max(row1 + kGrowMarginCells, r0 + geometry_.height());
  } else {
    col0 -= kGrowMarginCells;
    row0 -= kGrowMarginCells;
    col1 += kGrowMarginCells;
    row1 += kGrowMarginCells;
  }
  const auto width = static_cast<size_t>(col1 - col0);
  const auto height = static_cast<size_t>(row1 - row0);
  if (width * height > kMaxCells) return false;
  GridGeometry grown(res, Eigen::Vector2d(col0 * res, row0 * res), static_cast<int>(width),
                     static_cast<int>(height));
  std::vector<GridCell> cells(width * height);
  if (!cells_.empty()) {
    const Cell at = grown.world_to_cell(geometry_.cell_center({0, 0}));
    for (int r = 0; r < geometry_.height(); ++r) {
      const auto from = cells_.begin() + static_cast<std::ptrdiff_t>(geometry_.index({0, r}));
      std::copy(from, from + geometry_.width(),
                cells.begin() + static_cast<std::ptrdiff_t>(grown.index({at.col, at.row + r})));
    }
  }
  geometry_ = grown;
  cells_ = std::move(cells);
  return true;
}

void LogOddsGrid::add(GridCell& cell, float log_odds, float limit) {
  cell.log_odds = std::clamp(cell.log_odds + log_odds, -limit, limit);
  cell.probability = 1.0f - 1.0f / (1.0f + std::exp(cell.log_odds));
}

// How far from `sensor` a beam ending at `end` passes cells (squared, m^2); infinite without a
// margin (then every cell of its line but the end's).
double LogOddsGrid::passed_within2(const Eigen::Vector2d& sensor, const Eigen::Vector2d& end,
                                   const LogOddsUpdate& update) {
  const double range = (end - sensor).norm();
  const double margin = std::max(update.end_margin, update.end_margin_fraction * range);
  if (!(margin > 0.0)) return INFINITY;
  const double passed = std::max(0.0, range - margin);
  return passed * passed;
}

bool LogOddsGrid::draw(const Eigen::Vector2d& sensor, const std::vector<Eigen::Vector2d>& ends,
                       const LogOddsUpdate& update) {
  Eigen::Vector2d lo = sensor, hi = sensor;
  for (const auto& e : ends) {
    lo = lo.cwiseMin(e);
    hi = hi.cwiseMax(e);
  }
  if (!lo.allFinite() || !hi.allFinite() || !cover(lo, hi)) return false;
  const uint32_t free_mark = scan_mark_ += 2;
  const uint32_t end_mark = free_mark + 1;
  const Cell from = geometry_.world_to_cell(sensor);
  for (const auto& e : ends) {
    const Cell to = geometry_.world_to_cell(e);
    const double passed2 = passed_within2(sensor, e, update);
    const bool whole_line = std::isinf(passed2);
    walk_line(from, to, [&](const Cell& c) {
      if (!whole_line && (geometry_.cell_center(c) - sensor).squaredNorm() > passed2) return false;
      GridCell& cell = cells_[geometry_.index(c)];
      if (cell.mark < free_mark) {
        add(cell, update.free, update.limit);
        cell.mark = free_mark;
      }
      return true;
    });
    GridCell& end = cells_[geometry_.index(to)];
    if (end.mark == end_mark) continue;
    // A cell another beam passed in this scan: its free update is undone first.
    if (end.mark == free_mark) add(end, -update.free, update.limit);
    add(end, update.occupied, update.limit);
    end.mark = end_mark;
  }
  return true;
}

}  // namespace slamnav::mapper
