#pragma once
// Finished submaps' walls for the ICP check of a loop candidate: a submap's scans redrawn in
// its local frame, normals fresh. A finished submap keeps only its search grid (its map would
// hold memory for the whole run), so the walls are redrawn when needed, a few ms each. They are
// drawn in a background thread from the moment a submap is a loop candidate (prepare), so that
// the check, a few searches later, seldom waits; what walls() gives is the same map either way.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <vector>

#include "scan_map.hpp"
#include "slamnav/common/pose2.hpp"

namespace slamnav::mapper {

using ScanPoints = std::shared_ptr<const std::vector<Eigen::Vector2d>>;

struct ScanToDraw {
  Pose2 pose;
  Eigen::Vector2d sensor;
  ScanPoints points;  // robot frame
};

// A scan drawn into `map` at `pose` (its points are in the robot frame).
void draw_scan(ScanMap& map, const Pose2& pose, const Eigen::Vector2d& sensor,
               const std::vector<Eigen::Vector2d>& points);
// Each in turn.
void draw_scans(ScanMap& map, const std::vector<ScanToDraw>& scans);

class SubmapWalls {
 public:
  // The submap's scans to draw, asked for only when a drawing starts.
  using Scans = std::function<std::vector<ScanToDraw>()>;

  // `how`: the submaps' map settings; `keep`: walls held at most, the most recently asked for
  // (more while drawings are under way).
  SubmapWalls(const MapConfig& how, size_t keep);
  // Starts drawing submap `s`'s walls in the background unless they are held already.
  void prepare(size_t s, const Scans& scans);
  // Submap `s`'s walls: waits for a drawing under way, draws them now when not prepared.
  const ScanMap& walls(size_t s, const Scans& scans);
  size_t held() const { return entries_.size(); }

 private:
  struct Entry {
    size_t submap = 0;
    uint64_t last_asked = 0;
    std::future<ScanMap> drawing;  // from std::async: destroying it waits for the drawing
    std::optional<ScanMap> map;    // once drawn
  };
  Entry* find(size_t s);
  Entry& add(size_t s);
  void drop_least_recent();

  MapConfig how_;
  size_t keep_;
  uint64_t asks_ = 0;
  std::vector<std::unique_ptr<Entry>> entries_;
};

}  // namespace slamnav::mapper
