#pragma once
// Obstacles a depth camera sees between the floor and the robot's top, which the LIDAR's plane
// passes over or under (a table top, a low box): a layer of its own beside the scan map, whose
// cells block the pathing map as the scan map's obstacles do (docs/mapper.md, "Obstacles from
// depth"). A cell gains evidence in each frame that has a point on it between the heights, and
// remembers the lowest and highest; it loses evidence in each frame with no such point on it
// where a ray passes through it between those (what was there is gone: a ray under a table's
// top is not), or ends on its floor; a cell seen only as a surface counts as 10 cm deep. No LCM.
#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "slamnav/common/config.hpp"
#include "slamnav/common/depth_image.hpp"
#include "slamnav/common/occupancy_map.hpp"
#include "slamnav/common/odometry_buffer.hpp"
#include "slamnav/common/pose2.hpp"

namespace slamnav::mapper {

struct DepthLayerConfig {
  bool enabled = false;
  double min_height = 0.05;  // m above the floor: below it is floor (and the depth's noise)
  double max_height = 0.55;  // m: the robot's top (0.50 m) and a margin
  double max_range = 3.0;    // m of depth used: the noise grows with its square
  int stride = 4;            // every stride-th pixel of every stride-th row
  int hits = 2;              // frames with a point on a cell before it blocks
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("min_height", min_height, config::in_range(0.0, 2.0));
    v("max_height", max_height, config::in_range(0.05, 5.0));
    v("max_range", max_range, config::in_range(0.1, 30.0));
    v("stride", stride, config::in_range(1, 64));
    v("hits", hits, config::in_range(1, 100));
  }
};

class DepthLayer {
 public:
  DepthLayer(const DepthLayerConfig& config, double resolution);

  // A frame that passed depth_frame_problem, taken with the robot at `pose` in the map.
  void add(const DepthImage& frame, const Pose2& pose);
  // The centres of the cells that block.
  std::vector<Eigen::Vector2d> obstacles() const;
  size_t blocking_cells() const;
  // Blocks every cell of `pathing` within `robot_radius` of a blocking cell.
  void block(OccupancyMap& pathing, double robot_radius) const;
  size_t cells_with_evidence() const { return evidence_.size(); }

 private:
  struct Evidence {
    int frames = 0;                  // frames' worth, 1 .. hits + 1
    double bottom = 0.0, top = 0.0;  // m, the lowest and highest points seen on the cell
  };
  int64_t key(const Eigen::Vector2d& p) const;
  Eigen::Vector2d centre(int64_t key) const;
  // The cells a ray from `camera` to `end` (map frame, heights included) passes through between
  // their lowest and highest points, into `through`.
  void passed_through_obstacles(const Eigen::Vector3d& camera, const Eigen::Vector3d& end,
                                std::unordered_set<int64_t>& through) const;

  DepthLayerConfig config_;
  double resolution_;
  std::unordered_map<int64_t, Evidence> evidence_;
};

// The layer fed in message order but placed by time, so a replay at any speed builds the same
// one: frames wait until a scan's pose at or after them is known, and go in at that pose moved
// back by the odometry between (or at the scan's pose itself, within kNearScanUs, with no
// odometry: Hector).
class DepthObstacles {
 public:
  static constexpr int64_t kNearScanUs = 150'000;
  static constexpr size_t kMaxWaiting = 30;  // 3 s of frames at 10 Hz; older ones are dropped

  DepthObstacles(const DepthLayerConfig& config, double resolution);
  void on_odometry(int64_t utime, const Pose2& odometry_pose);
  // A frame that passed depth_frame_problem.
  void on_frame(DepthImage frame);
  // The robot's map pose at a scan's time: the frames up to it go into the layer.
  void on_pose(int64_t utime, const Pose2& map_pose);

  const DepthLayer& layer() const { return layer_; }
  int frames_used() const { return used_; }
  int frames_dropped() const { return dropped_; }

 private:
  std::optional<Pose2> pose_at(int64_t utime, int64_t scan_utime, const Pose2& scan_pose) const;

  DepthLayer layer_;
  OdometryBuffer odometry_;
  std::deque<DepthImage> waiting_;
  int used_ = 0;
  int dropped_ = 0;
};

}  // namespace slamnav::mapper
