#include "submap_walls.hpp"

#include <algorithm>

namespace slamnav::mapper {
namespace {

ScanMap draw_walls(const MapConfig& how, const std::vector<ScanToDraw>& scans) {
  ScanMap map(how);
  draw_scans(map, scans);
  map.refresh_normals();
  return map;
}

}  // namespace

void draw_scan(ScanMap& map, const Pose2& pose, const Eigen::Vector2d& sensor,
               const std::vector<Eigen::Vector2d>& points) {
  std::vector<Eigen::Vector2d> world;
  transform_points(pose, points, world);
  map.integrate(pose.transform(sensor), world, true);
}

void draw_scans(ScanMap& map, const std::vector<ScanToDraw>& scans) {
  for (const auto& d : scans) draw_scan(map, d.pose, d.sensor, *d.points);
}

SubmapWalls::SubmapWalls(const MapConfig& how, size_t keep)
    : how_(how), keep_(std::max<size_t>(1, keep)) {}

SubmapWalls::Entry* SubmapWalls::find(size_t s) {
  for (auto& e : entries_)
    if (e->submap == s) return e.get();
  return nullptr;
}

SubmapWalls::Entry& SubmapWalls::add(size_t s) {
  auto entry = std::make_unique<Entry>();
  entry->submap = s;
  entries_.push_back(std::move(entry));
  return *entries_.back();
}

void SubmapWalls::prepare(size_t s, const Scans& scans) {
  Entry* e = find(s);
  if (e == nullptr) {
    e = &add(s);
    // The scans move into the task's body: a task's captures live as long as its future.
    e->drawing = std::async(std::launch::async, [how = how_, scans = scans()]() mutable {
      const std::vector<ScanToDraw> to_draw = std::move(scans);
      return draw_walls(how, to_draw);
    });
  }
  e->last_asked = ++asks_;
  drop_least_recent();
}

const ScanMap& SubmapWalls::walls(size_t s, const Scans& scans) {
  Entry* e = find(s);
  if (e == nullptr) {
    e = &add(s);
    e->map.emplace(draw_walls(how_, scans()));
  }
  if (!e->map) e->map.emplace(e->drawing.get());
  e->last_asked = ++asks_;
  drop_least_recent();
  return *e->map;
}

// The least recently asked for goes (destroying a drawing under way would wait for it; by the
// time one is the least recent it has long been done).
void SubmapWalls::drop_least_recent() {
  if (entries_.size() <= keep_) return;
  const auto oldest =
      std::min_element(entries_.begin(), entries_.end(),
                       [](const auto& a, const auto& b) { return a->last_asked < b->last_asked; });
  entries_.erase(oldest);
}

}  // namespace slamnav::mapper
