#include "map_accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "line_reader.hpp"

namespace slamnav::eval {
namespace {

// Distance from `point` along `direction` to the first occupied cell's centre. A mapped wall
// surface lies somewhere inside the cells its beams ended in; the centre is the unbiased
// guess (the cell's near edge would make every span about a cell short).
std::optional<double> to_wall(const OccupancyMap& map, const Eigen::Vector2d& point,
                              double direction, double max_length) {
  const double step = map.geometry().resolution() / 4.0;
  const Eigen::Vector2d d(std::cos(direction), std::sin(direction));
  for (double t = 0.0; t <= max_length; t += step) {
    const Cell c = map.geometry().world_to_cell(point + t * d);
    if (!map.geometry().contains(c)) return std::nullopt;
    if (map.at(c) == kCellOccupied)
      return std::max(0.0, (map.geometry().cell_center(c) - point).dot(d));
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> measure_span(const OccupancyMap& map, const Eigen::Vector2d& point,
                                   double direction, double max_length) {
  const auto forward = to_wall(map, point, direction, max_length);
  const auto backward = to_wall(map, point, direction + M_PI, max_length);
  if (!forward || !backward) return std::nullopt;
  return *forward + *backward;
}

std::vector<SpanError> map_accuracy(const OccupancyMap& map,
                                    const std::vector<FeatureSpan>& spans) {
  std::vector<SpanError> out;
  for (const auto& s : spans)
    out.push_back(
        {s.name, s.length, measure_span(map, s.point, s.direction, 2.0 * s.length + 1.0)});
  return out;
}

double free_area_m2(const OccupancyMap& map) {
  const auto free = std::count(map.cells().begin(), map.cells().end(), kCellFree);
  const double res = map.geometry().resolution();
  return static_cast<double>(free) * res * res;
}

double crisp_share(const OccupancyMap& map) {
  const auto& g = map.geometry();
  const auto is_free = [&](int col, int row) {
    const Cell c{col, row};
    return g.contains(c) && map.at(c) == kCellFree;
  };
  const int directions[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  size_t occupied = 0, crisp = 0;
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) {
      if (map.at({col, row}) != kCellOccupied) continue;
      ++occupied;
      for (const auto& d : directions) {
        if (is_free(col + d[0], row + d[1]) != is_free(col - d[0], row - d[1])) {
          ++crisp;
          break;
        }
      }
    }
  }
  if (occupied == 0) throw std::invalid_argument("crisp share: the map has no occupied cell");
  return static_cast<double>(crisp) / static_cast<double>(occupied);
}

namespace {

bool surface_within(const OccupancyMap& surfaces, const Eigen::Vector2d& p, double tolerance) {
  const auto& g = surfaces.geometry();
  const Cell centre = g.world_to_cell(p);
  const int reach = static_cast<int>(std::ceil(tolerance / g.resolution()));
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const Cell c{centre.col + dc, centre.row + dr};
      if (g.contains(c) && surfaces.at(c) == kCellOccupied &&
          (g.cell_center(c) - p).norm() <= tolerance)
        return true;
    }
  }
  return false;
}

}  // namespace

double stray_obstacle_area(const OccupancyMap& map, const OccupancyMap& surfaces,
                           double tolerance) {
  if (!(tolerance > 0.0))
    throw std::invalid_argument("stray obstacles: the tolerance must be positive");
  const auto& g = map.geometry();
  size_t occupied = 0, stray = 0;
  for (size_t i = 0; i < map.cells().size(); ++i) {
    if (map[i] != kCellOccupied) continue;
    ++occupied;
    if (!surface_within(surfaces, g.cell_center(g.cell_of_index(i)), tolerance)) ++stray;
  }
  if (occupied == 0) throw std::invalid_argument("stray obstacles: the map has no occupied cell");
  return static_cast<double>(stray) * g.resolution() * g.resolution();
}

std::pair<OccupancyMap, double> without_obstacles_near(const OccupancyMap& map,
                                                       const std::vector<Eigen::Vector2d>& centres,
                                                       double reach, const OccupancyMap& surfaces,
                                                       double tolerance) {
  OccupancyMap out = map;
  const auto& g = map.geometry();
  const int cells = static_cast<int>(std::ceil(reach / g.resolution()));
  size_t left_out = 0;
  for (const auto& centre : centres) {
    const Cell c = g.world_to_cell(centre);
    for (int dr = -cells; dr <= cells; ++dr) {
      for (int dc = -cells; dc <= cells; ++dc) {
        const Cell n{c.col + dc, c.row + dr};
        if (!g.contains(n) || out.at(n) != kCellOccupied ||
            (g.cell_center(n) - centre).norm() > reach ||
            surface_within(surfaces, g.cell_center(n), tolerance))
          continue;
        out.at(n) = kCellFree;
        ++left_out;
      }
    }
  }
  return {out, static_cast<double>(left_out) * g.resolution() * g.resolution()};
}

std::vector<FeatureSpan> read_spans(const std::string& path) {
  LineReader in(path);
  std::vector<FeatureSpan> spans;
  std::string line;
  while (in.next(line)) {
    const auto f = split_fields(line);
    if (f.empty() || f[0][0] == '#') continue;
    FeatureSpan s;
    double x = 0, y = 0;
    if (f.size() != 5 || !parse_double(f[1], x) || !parse_double(f[2], y) ||
        !parse_double(f[3], s.direction) || !parse_double(f[4], s.length)) {
      throw ReadError(path + ":" + std::to_string(in.line_number()) +
                      ": expected 'name x y direction length'");
    }
    s.name = f[0];
    s.point = {x, y};
    spans.push_back(s);
  }
  return spans;
}

void write_spans(const std::string& path, const std::vector<FeatureSpan>& spans) {
  std::ofstream out(path);
  out << "# name x y direction_rad length_m\n";
  for (const auto& s : spans) {
    out << s.name << ' ' << s.point.x() << ' ' << s.point.y() << ' ' << s.direction << ' '
        << s.length << '\n';
  }
  if (!out) throw ReadError(path + ": cannot write");
}

double largest_span_error(const std::vector<SpanError>& errors) {
  std::optional<double> worst;
  for (const auto& e : errors) {
    if (e.measured) worst = std::max(worst.value_or(0.0), std::abs(e.error()));
  }
  if (!worst) {
    throw std::invalid_argument(errors.empty()
                                    ? std::string("no spans to measure")
                                    : "none of the " + std::to_string(errors.size()) +
                                          " spans found both walls in the map: no error to report");
  }
  return *worst;
}

}  // namespace slamnav::eval
