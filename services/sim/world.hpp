#pragma once
// The simulated world: walls and furniture as line segments, thin poles as circles, so ray
// casting is exact geometry. Built-in worlds carry feature spans (true wall-to-wall distances)
// for map-accuracy checks.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "evaluation/map_accuracy.hpp"
#include "sim_config.hpp"
#include "slamnav/common/occupancy_map.hpp"
#include "slamnav/common/pose2.hpp"

namespace slamnav::sim {

struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
  bool glass = false;  // a glass door: the LIDAR sees through it unless the beam is near-normal
  bool solid_side = false;  // a side of a solid where the scan plane cuts it (not a whole wall)
};

struct Circle {
  Eigen::Vector2d centre;
  double radius;
};

// A box with a height: a table's top or leg, a low box on the floor. The LIDAR sees the ones
// its scan plane cuts (World::solid adds their sides as segments); the robot's body hits the
// ones below its top; a depth camera sees them all.
struct Solid {
  Eigen::Vector3d min;
  Eigen::Vector3d max;
};

// Where a ray from `o` along the unit direction `d` first meets the segment or the circle, as a
// distance along `d`, if it does.
std::optional<double> ray_segment(const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                                  const Segment& s);
std::optional<double> ray_circle(const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                                 const Circle& c);

class World {
 public:
  // The hoverboard's RPLIDAR scans 0.30 m above the floor; the robot with its camera mast is
  // 0.50 m tall. Walls are 2.5 m high.
  static constexpr double kScanHeight = 0.30;
  static constexpr double kBodyHeight = 0.50;
  static constexpr double kWallHeight = 2.5;

  std::string name;
  std::vector<Segment> segments;
  std::vector<Circle> circles;
  std::vector<Solid> solids;             // everything with a height other than the walls
  std::vector<eval::FeatureSpan> spans;  // true distances for map-accuracy checks
  Pose2 start;                           // where the robot starts
  std::optional<OccupancyMap> grid;      // a loaded map_server world: occupied cells are walls

  void wall(double x1, double y1, double x2, double y2) {
    segments.push_back({{x1, y1}, {x2, y2}, false});
  }
  // An axis-aligned box (desk, shelf, pillar) of its four sides.
  void box(double x1, double y1, double x2, double y2);
  // An axis-aligned box from z1 to z2 above the floor; its sides are walls to the LIDAR where
  // the scan plane cuts it.
  void solid(double x1, double y1, double x2, double y2, double z1, double z2);
  // A table: four legs of 4 cm and a top of 4 cm ending at `height`.
  void table(double x1, double y1, double x2, double y2, double height);
  // Side of the square door frames (m).
  static constexpr double kFrame = 0.05;
  // A wall along x or y with door gaps of `door` width centred at `gaps`; each gap is framed
  // by kFrame x kFrame boxes at the wall's ends (the jambs).
  void wall_with_doors(double x1, double y1, double x2, double y2, const std::vector<double>& gaps,
                       double door);

  // Distance along the ray to the first surface, or nullopt within max_range. `extra` is a
  // moving obstacle where it is at the ray's time.
  std::optional<double> cast(const Eigen::Vector2d& origin, double angle, double max_range,
                             const Circle* extra = nullptr) const;
  // Distance from `p` to the nearest surface the body can hit (for footprint collisions):
  // walls, poles, and solids lower than the body's top, seen by the LIDAR or not.
  double clearance(const Eigen::Vector2d& p, const Circle* extra = nullptr) const;
  // Axis-aligned bounds of everything in the world: (min, max).
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const;
  // What the LIDAR's plane can meet, as a grid of `resolution` with a metre of margin: the
  // cells a wall or a pole passes through are occupied, the rest free (a loaded map's own
  // cells, its unknown as walls). A mapper's final map is checked against it for obstacles
  // that are not there (a walking person's trail).
  OccupancyMap surface_map(double resolution) const;
};

// (a) office/lab like the thesis's test area: about 30 x 30 m, corridors, rooms with 0.9-1.2 m
// doors, desks and shelves, a closed perimeter.
World office_world();
// (b) a small room with a V-shaped obstacle and an office chair (a 5 cm pole; its wheels are
// below the scan plane).
World small_room_world();
// (b'') a 6 x 5 m room with what the LIDAR's plane misses: two low tables (top 0.42 m, their
// legs seen) and two low boxes (0.15 m) on the floor, for obstacles seen only in depth.
World furniture_room_world();
// (b') the Hector robot's experiment room: 12 x 8.4 m and empty, for wall following.
World hector_room_world();
// (c) a long featureless corridor, the hard case for scan matching.
World corridor_world();
// (d) a room with inner semi-closed spaces (the thesis's "incomplete map" case).
World semi_closed_world();
// (e) a ring corridor 3 m wide around two rooms: a 76 m loop (on its centre line) that only
// a map which closes its loops draws as one closed ring.
World loop_world();
// By name: "office", "small_room", "furniture_room", "hector_room", "corridor", "semi_closed",
// "loop". Throws listing
// the names.
World builtin_world(const std::string& name);
// A world from a map_server map (image + YAML); unknown cells count as walls, since the
// robot must not drive where the map says nothing. Starts at the first free cell with room
// for a 0.3 m footprint near the map's centre, unless the scenario gives a start.
World map_world(const std::string& yaml_path);
// A built-in name, or a path ending in .yaml.
World load_world(const std::string& name_or_path);

// Where the walking person is at simulated time `utime` (us since the simulation started),
// walking without stopping; none once they have walked walk_distance.
std::optional<Circle> person_at(const PersonConfig& person, int64_t utime);
// Where the person is after walking `walked` metres along their back-and-forth path (negative:
// back past its start; NaN: gone), and the direction the path runs there (unit; zero on a path
// of no length; a person who turned back walks against it).
std::optional<Circle> person_after(const PersonConfig& person, double walked,
                                   Eigen::Vector2d* heading = nullptr);
const char* builtin_world_names();

}  // namespace slamnav::sim
