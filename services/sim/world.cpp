#include "world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "slamnav/common/segment.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav::sim {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double point_segment(const Eigen::Vector2d& p, const Segment& s) {
  const double t = std::clamp(segment_fraction(s.a, s.b, p), 0.0, 1.0);
  return (p - (s.a + t * (s.b - s.a))).norm();
}

}  // namespace

std::optional<double> ray_segment(const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                                  const Segment& s) {
  const Eigen::Vector2d e = s.b - s.a;
  const double denom = cross(d, e);
  if (std::abs(denom) < 1e-12) return std::nullopt;  // parallel
  const Eigen::Vector2d w = s.a - o;
  const double t = cross(w, e) / denom;
  const double u = cross(w, d) / denom;
  if (t <= 1e-9 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

std::optional<double> ray_circle(const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                                 const Circle& c) {
  const Eigen::Vector2d oc = o - c.centre;
  const double b = oc.dot(d);
  const double disc = b * b - (oc.squaredNorm() - c.radius * c.radius);
  if (disc < 0.0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  if (t <= 1e-9) return std::nullopt;
  return t;
}

void World::box(double x1, double y1, double x2, double y2) {
  wall(x1, y1, x2, y1);
  wall(x2, y1, x2, y2);
  wall(x2, y2, x1, y2);
  wall(x1, y2, x1, y1);
}

void World::solid(double x1, double y1, double x2, double y2, double z1, double z2) {
  solids.push_back({{std::min(x1, x2), std::min(y1, y2), std::min(z1, z2)},
                    {std::max(x1, x2), std::max(y1, y2), std::max(z1, z2)}});
  const Solid& b = solids.back();
  if (b.min.z() > kScanHeight || kScanHeight > b.max.z()) return;
  const Eigen::Vector2d corners[4] = {
      b.min.head<2>(), {b.max.x(), b.min.y()}, b.max.head<2>(), {b.min.x(), b.max.y()}};
  for (int i = 0; i < 4; ++i) segments.push_back({corners[i], corners[(i + 1) % 4], false, true});
}

void World::table(double x1, double y1, double x2, double y2, double height) {
  constexpr double kLeg = 0.04;
  for (const double x : {x1, x2 - kLeg})
    for (const double y : {y1, y2 - kLeg}) solid(x, y, x + kLeg, y + kLeg, 0.0, height - kLeg);
  solid(x1, y1, x2, y2, height - kLeg, height);
}

void World::wall_with_doors(double x1, double y1, double x2, double y2,
                            const std::vector<double>& gaps, double door) {
  const bool along_x = std::abs(y2 - y1) < 1e-9;
  const double from = along_x ? std::min(x1, x2) : std::min(y1, y2);
  const double to = along_x ? std::max(x1, x2) : std::max(y1, y2);
  std::vector<double> sorted = gaps;
  std::sort(sorted.begin(), sorted.end());
  double cursor = from;
  // A door's frame: the wall's last kFrame metres beside the door are a kFrame-thick box. A
  // wall here is a line with no thickness, and without the frame a LIDAR standing in the
  // doorway on the wall's own line saw past its end: beams ran along inside the wall for
  // metres and the mapper cleared the whole wall (the robot then met the jamb it had erased).
  const double half = kFrame / 2.0;
  auto frame = [&](double at, double inwards) {
    const double a = std::min(at, at + inwards), b = std::max(at, at + inwards);
    if (along_x)
      box(a, y1 - half, b, y1 + half);
    else
      box(x1 - half, a, x1 + half, b);
  };
  auto piece = [&](double a, double b, bool door_before, bool door_after) {
    if (b - a < 1e-6) return;
    if (along_x)
      wall(a, y1, b, y1);
    else
      wall(x1, a, x1, b);
    if (door_before) frame(a, std::min(kFrame, b - a));
    if (door_after) frame(b, -std::min(kFrame, b - a));
  };
  bool door_before = false;
  for (double g : sorted) {
    piece(cursor, g - door / 2.0, door_before, true);
    cursor = g + door / 2.0;
    door_before = true;
  }
  piece(cursor, to, door_before, false);
}

namespace {

bool blocked(const OccupancyMap& map, const Eigen::Vector2d& p) {
  const Cell c = map.geometry().world_to_cell(p);
  return !map.geometry().contains(c) || map.at(c) != kCellFree;
}

// Marches the ray in quarter cells; the hit is where it enters a blocked cell.
std::optional<double> grid_cast(const OccupancyMap& map, const Eigen::Vector2d& o,
                                const Eigen::Vector2d& d, double max_range) {
  const double step = map.geometry().resolution() / 4.0;
  for (double t = 0.0; t <= max_range; t += step) {
    if (blocked(map, o + t * d)) return t;
  }
  return std::nullopt;
}

double grid_clearance(const OccupancyMap& map, const Eigen::Vector2d& p, double search) {
  const auto& g = map.geometry();
  const Cell centre = g.world_to_cell(p);
  const int reach = static_cast<int>(std::ceil(search / g.resolution()));
  double best = search;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const Cell c{centre.col + dc, centre.row + dr};
      if (g.contains(c) && map.at(c) == kCellFree) continue;
      // Distance to the cell's square, not its centre.
      const Eigen::Vector2d q = g.cell_center(c);
      const double h = g.resolution() / 2.0;
      const double dx = std::max(0.0, std::abs(p.x() - q.x()) - h);
      const double dy = std::max(0.0, std::abs(p.y() - q.y()) - h);
      best = std::min(best, std::hypot(dx, dy));
    }
  }
  return best;
}

}  // namespace

std::optional<double> World::cast(const Eigen::Vector2d& origin, double angle, double max_range,
                                  const Circle* extra) const {
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  double best = std::numeric_limits<double>::infinity();
  if (grid) {
    if (const auto t = grid_cast(*grid, origin, d, max_range)) best = *t;
  }
  for (const auto& s : segments) {
    const auto t = ray_segment(origin, d, s);
    if (!t || *t >= best) continue;
    if (s.glass) {
      // Glass returns only near normal incidence; otherwise the beam passes through.
      const Eigen::Vector2d e = (s.b - s.a).normalized();
      if (std::abs(d.dot(e)) > std::sin(10.0 * M_PI / 180.0)) continue;
    }
    best = *t;
  }
  for (const auto& c : circles) {
    if (const auto t = ray_circle(origin, d, c); t && *t < best) best = *t;
  }
  if (extra) {
    if (const auto t = ray_circle(origin, d, *extra); t && *t < best) best = *t;
  }
  if (best > max_range) return std::nullopt;
  return best;
}

double World::clearance(const Eigen::Vector2d& p, const Circle* extra) const {
  double best = std::numeric_limits<double>::infinity();
  if (extra) best = (p - extra->centre).norm() - extra->radius;
  if (grid)
    best = std::min(best, grid_clearance(*grid, p, 1.0));  // collisions only need the near field
  for (const auto& s : segments) best = std::min(best, point_segment(p, s));
  for (const auto& c : circles) best = std::min(best, (p - c.centre).norm() - c.radius);
  for (const auto& b : solids) {
    if (b.min.z() >= kBodyHeight) continue;  // the body passes under it
    const Eigen::Vector2d lo = b.min.head<2>(), hi = b.max.head<2>();
    const Eigen::Vector2d outside = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
    best = std::min(best, outside.norm());
  }
  return best;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> World::bounds() const {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  if (grid) {
    const auto& g = grid->geometry();
    lo = g.origin();
    hi = g.origin() + Eigen::Vector2d(g.width(), g.height()) * g.resolution();
  }
  for (const auto& s : segments) {
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
  }
  for (const auto& c : circles) {
    lo = lo.cwiseMin(c.centre - Eigen::Vector2d::Constant(c.radius));
    hi = hi.cwiseMax(c.centre + Eigen::Vector2d::Constant(c.radius));
  }
  return {lo, hi};
}

OccupancyMap World::surface_map(double resolution) const {
  if (grid) {
    OccupancyMap out = *grid;
    for (auto& v : out.cells()) v = v == kCellFree ? kCellFree : kCellOccupied;
    return out;
  }
  const auto [lo, hi] = bounds();
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(1.0);
  const Eigen::Vector2d size = (hi - lo + 2.0 * margin) / resolution;
  OccupancyMap out(GridGeometry(resolution, lo - margin, static_cast<int>(std::ceil(size.x())),
                                static_cast<int>(std::ceil(size.y()))),
                   kCellFree);
  // Points a quarter cell apart along each surface mark every cell it passes through.
  const auto mark_path = [&](const auto& point_at, double length) {
    const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * resolution))));
    for (int i = 0; i <= steps; ++i) {
      const Cell c = out.geometry().world_to_cell(point_at(static_cast<double>(i) / steps));
      if (out.geometry().contains(c)) out.at(c) = kCellOccupied;
    }
  };
  for (const auto& s : segments) {
    mark_path([&](double t) -> Eigen::Vector2d { return s.a + t * (s.b - s.a); },
              (s.b - s.a).norm());
  }
  for (const auto& c : circles) {
    mark_path(
        [&](double t) -> Eigen::Vector2d {
          const double a = 2.0 * M_PI * t;
          return c.centre + c.radius * Eigen::Vector2d(std::cos(a), std::sin(a));
        },
        2.0 * M_PI * c.radius);
  }
  return out;
}

World office_world() {
  World w;
  w.name = "office";
  w.box(0, 0, 30, 30);  // closed perimeter
  // A corridor along y = 13.5..16.5 with rooms north and south, and a cross corridor.
  w.wall_with_doors(0, 13.5, 30, 13.5, {4, 11, 19, 26}, 1.0);  // south corridor wall
  w.wall_with_doors(0, 16.5, 30, 16.5, {4, 11, 19, 26}, 0.9);  // north corridor wall
  for (double x : {7.5, 15.0, 22.5}) {
    w.wall(x, 0, x, 13.5);   // south rooms
    w.wall(x, 16.5, x, 30);  // north rooms
  }
  // Desks (0.8 x 1.6 m) and shelves (0.4 m deep) in the rooms.
  for (double x0 : {0.0, 7.5, 15.0, 22.5}) {
    w.box(x0 + 1.5, 3.0, x0 + 3.1, 3.8);
    w.box(x0 + 4.0, 7.0, x0 + 5.6, 7.8);
    w.box(x0 + 0.0, 10.0, x0 + 0.4, 12.5);
    w.box(x0 + 2.0, 20.0, x0 + 3.6, 20.8);
    w.box(x0 + 3.5, 25.0, x0 + 5.1, 25.8);
    w.box(x0 + 7.1, 18.0, x0 + 7.5, 21.0);
  }
  w.start = {2.0, 15.0, 0.0};
  // Lines chosen to miss doors and furniture. The corridor runs wall to wall over 30 m (the
  // thesis measured a 26.6 m span).
  w.spans = {{"corridor_length", {12.0, 15.0}, 0.0, 30.0},
             {"corridor_width", {9.0, 15.0}, M_PI / 2, 3.0},
             {"room_sw_width", {5.0, 5.5}, 0.0, 7.5},
             {"room_ne_depth", {23.0, 23.0}, M_PI / 2, 13.5}};
  return w;
}

World small_room_world() {
  World w;
  w.name = "small_room";
  w.box(0, 0, 6, 4);
  w.wall(3.0, 2.6, 3.8, 1.8);  // a V-shaped obstacle
  w.wall(3.8, 1.8, 4.6, 2.6);
  w.circles.push_back({{1.8, 2.8}, 0.025});  // the office chair's pole
  w.start = {1.0, 1.0, 0.0};
  w.spans = {{"room_width", {1.0, 1.0}, 0.0, 6.0}, {"room_depth", {1.0, 1.0}, M_PI / 2, 4.0}};
  return w;
}

World furniture_room_world() {
  World w;
  w.name = "furniture_room";
  w.box(0, 0, 6, 5);
  w.table(1.5, 3.0, 2.7, 3.8, 0.42);  // coffee tables: the LIDAR sees their legs only
  w.table(3.8, 1.0, 4.6, 2.2, 0.42);
  w.solid(2.6, 1.2, 3.0, 1.6, 0.0, 0.15);  // low boxes: the LIDAR sees nothing of them
  w.solid(4.4, 3.4, 4.9, 3.8, 0.0, 0.15);
  w.start = {1.0, 1.0, 0.0};
  w.spans = {{"room_width", {1.0, 0.5}, 0.0, 6.0}, {"room_depth", {1.0, 0.5}, M_PI / 2, 5.0}};
  return w;
}

// The room of the Hector robot's experiment (12 x 8.4 m, empty), for wall following.
World hector_room_world() {
  World w;
  w.name = "hector_room";
  w.box(0, 0, 12, 8.4);
  w.start = {3.0, 2.0, 0.3};
  w.spans = {{"room_width", {6.0, 4.2}, 0.0, 12.0}, {"room_depth", {6.0, 4.2}, M_PI / 2, 8.4}};
  return w;
}

World corridor_world() {
  World w;
  w.name = "corridor";
  w.box(0, 0, 40, 2);
  w.start = {1.0, 1.0, 0.0};
  w.spans = {{"corridor_length", {20.0, 1.0}, 0.0, 40.0},
             {"corridor_width", {20.0, 1.0}, M_PI / 2, 2.0}};
  return w;
}

World semi_closed_world() {
  World w;
  w.name = "semi_closed";
  w.box(0, 0, 12, 10);
  // Two 3 x 3 m inner spaces, each entered through a 1 m opening: an explorer that only
  // follows the outside of the known map never maps them.
  w.wall(2, 6, 5, 6);
  w.wall(2, 6, 2, 9);
  w.wall(5, 6, 5, 9);
  w.wall(2, 9, 3, 9);
  w.wall(4, 9, 5, 9);
  w.wall(7, 2, 10, 2);
  w.wall(7, 2, 7, 5);
  w.wall(10, 2, 10, 5);
  w.wall(7, 5, 8, 5);
  w.wall(9, 5, 10, 5);
  w.start = {1.0, 1.0, 0.0};
  w.spans = {{"room_width", {6.0, 0.8}, 0.0, 12.0},
             {"inner_a_width", {3.5, 7.5}, 0.0, 3.0},
             {"room_depth", {6.0, 5.0}, M_PI / 2, 10.0}};
  return w;
}

World loop_world() {
  World w;
  w.name = "loop";
  w.box(0, 0, 26, 18);  // outer wall
  // The inner block: two rooms, the west one entered from the south corridor, the east one
  // from the north corridor, so no shortcut crosses the ring.
  w.wall_with_doors(3, 3, 23, 3, {7}, 1.0);
  w.wall_with_doors(3, 15, 23, 15, {19}, 1.0);
  w.wall(3, 3, 3, 15);
  w.wall(23, 3, 23, 15);
  w.wall(13, 3, 13, 15);
  w.box(6.0, 8.0, 7.6, 8.8);  // desks
  w.box(17.0, 10.0, 18.6, 10.8);
  // Shelves along the outer wall and pillars, so no stretch of the ring is a bare corridor.
  w.box(5.0, 0.0, 7.0, 0.4);
  w.box(16.0, 0.0, 17.5, 0.4);
  w.box(25.6, 6.0, 26.0, 8.0);
  w.box(8.0, 17.6, 10.0, 18.0);
  w.box(18.0, 17.6, 19.0, 18.0);
  w.box(0.0, 10.0, 0.4, 12.0);
  w.circles.push_back({{11.0, 2.7}, 0.15});
  w.circles.push_back({{14.0, 15.3}, 0.15});
  w.circles.push_back({{23.3, 12.0}, 0.15});
  w.start = {1.5, 6.0, M_PI / 2};
  w.spans = {{"south_length", {12.0, 1.5}, 0.0, 26.0},
             {"west_length", {1.5, 6.0}, M_PI / 2, 18.0},
             {"north_width", {12.0, 16.5}, M_PI / 2, 3.0},
             {"east_width", {24.5, 9.0}, 0.0, 3.0}};
  return w;
}

World map_world(const std::string& yaml_path) {
  World w;
  w.name = yaml_path;
  w.grid = load_map(yaml_path);
  const auto& g = w.grid->geometry();
  // The free cell with 0.3 m of room nearest the map's centre.
  const Eigen::Vector2d centre =
      g.origin() + Eigen::Vector2d(g.width(), g.height()) * (g.resolution() / 2.0);
  double best = std::numeric_limits<double>::infinity();
  bool found = false;
  for (size_t i = 0; i < g.cell_count(); i += 3) {
    const Eigen::Vector2d p = g.cell_center(g.cell_of_index(i));
    const double d = (p - centre).squaredNorm();
    if (d < best && (*w.grid)[i] == kCellFree && w.clearance(p) > 0.35) {
      best = d;
      w.start = {p.x(), p.y(), 0.0};
      found = true;
    }
  }
  if (!found)
    throw std::runtime_error(yaml_path + ": no free space with room for the robot in this map");
  return w;
}

World load_world(const std::string& name_or_path) {
  const std::string suffix = ".yaml";
  if (name_or_path.size() > suffix.size() &&
      name_or_path.compare(name_or_path.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return map_world(name_or_path);
  }
  return builtin_world(name_or_path);
}

std::optional<Circle> person_after(const PersonConfig& person, double walked,
                                   Eigen::Vector2d* heading) {
  if (heading) *heading = Eigen::Vector2d::Zero();
  if (!person.enabled || person.path.size() < 4) return std::nullopt;
  if (!std::isfinite(walked)) return std::nullopt;  // gone (walk_distance)
  std::vector<Eigen::Vector2d> points;
  for (size_t i = 0; i + 1 < person.path.size(); i += 2)
    points.emplace_back(person.path[i], person.path[i + 1]);
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  if (length <= 0.0) return Circle{points.front(), person.radius};
  // Back and forth: the distance walked folded into [0, length] (walked back past the start
  // too: a person who turned back).
  double s = std::fmod(walked, 2.0 * length);
  if (s < 0.0) s += 2.0 * length;
  const bool returning = s > length;
  if (returning) s = 2.0 * length - s;
  for (size_t i = 1; i < points.size(); ++i) {
    const double leg = (points[i] - points[i - 1]).norm();
    if (s <= leg || i + 1 == points.size()) {
      const double f = leg > 0.0 ? std::min(1.0, s / leg) : 0.0;
      if (heading && leg > 0.0)
        *heading = (returning ? -1.0 : 1.0) * (points[i] - points[i - 1]) / leg;
      return Circle{points[i - 1] + f * (points[i] - points[i - 1]), person.radius};
    }
    s -= leg;
  }
  return Circle{points.back(), person.radius};
}

std::optional<Circle> person_at(const PersonConfig& person, int64_t utime) {
  const double walked = person.speed * to_seconds(utime);
  if (person.walk_distance > 0.0 && walked > person.walk_distance) return std::nullopt;  // left
  return person_after(person, walked);
}

const char* builtin_world_names() {
  return "office, small_room, furniture_room, hector_room, corridor, semi_closed, loop";
}

World builtin_world(const std::string& name) {
  if (name == "office") return office_world();
  if (name == "small_room") return small_room_world();
  if (name == "furniture_room") return furniture_room_world();
  if (name == "hector_room") return hector_room_world();
  if (name == "corridor") return corridor_world();
  if (name == "semi_closed") return semi_closed_world();
  if (name == "loop") return loop_world();
  throw std::invalid_argument("world '" + name +
                              "' is not built in (built-in worlds: " + builtin_world_names() + ")");
}

}  // namespace slamnav::sim
