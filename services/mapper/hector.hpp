#pragma once
// Hector-style SLAM (Kohlbrecher et al. 2011) as a plain library, for robots without usable
// odometry: each scan is matched into a pyramid of log-odds grids by Gauss-Newton from a
// constant-velocity prior, and drawn into them once the pose moved far enough since the last
// drawing. It never reads odometry (the last reading is kept only to save map_from_odom) and
// has no loop closure. Time comes from the scans only, and from their order while their clock is
// broken (ClockCheck).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hector_matcher.hpp"
#include "mapper.hpp"

namespace slamnav::mapper {

struct HectorCounts {
  long map_updates = 0;
  long draws_refused = 0;  // scans too far out for the grid (LogOddsGrid::kMaxCells)
};
std::map<std::string, long> to_map(const HectorCounts& counts);

class HectorMapper {
 public:
  explicit HectorMapper(const MapperConfig& config, LiveMap live = LiveMap::kOff);

  void on_odometry(int64_t utime, const Pose2& odometry_pose);
  ScanUpdate on_scan(const LaserScan& scan);

  // The scans drawn into the grids, drawn as the ICP mapper draws its map (the saved and
  // published maps); kept up to date with LiveMap::kOn, else empty until render(). With
  // LiveMap::kOff the drawn scans are kept for render(); with kOn render() copies the live map.
  const ScanMap& map() const;
  ScanMap render() const;
  // map.cells, map_from_odom.txt, the visual and pathing maps (Mapper::save). A saved Hector
  // run cannot be resumed: the folder holds no log-odds grids.
  void save(const std::string& dir,
            const Pose2& odom_from_driver = Pose2()) const;  // Mapper::save's

  const TrackingCounts& counts() const { return counts_; }
  const HectorCounts& hector_counts() const { return hector_counts_; }
  const HectorPyramid& pyramid() const { return pyramid_; }
  size_t memory_bytes() const;

 private:
  struct DrawnScan {
    Pose2 pose;
    Eigen::Vector2d sensor;
    std::vector<Eigen::Vector2d> points;
  };
  // The motion the last two scans' velocity predicts over `duration_us` (none without them or
  // with constant_velocity off; the last step once while the scans' clock is broken).
  Pose2 motion_over(int64_t duration_us) const;
  Pose2 prior(int64_t utime) const;
  bool update_due(const Pose2& pose) const;
  void draw(const DrawnScan& scan);
  ScanUpdate judge(const LaserScan& scan, const Pose2& prior, const GaussNewtonFit& fit);

  MapperConfig config_;
  LiveMap live_;
  HectorPyramid pyramid_;
  std::optional<Pose2> last_odometry_;
  struct Stamped {
    int64_t utime;
    Pose2 pose;
  };
  std::optional<Stamped> last_, before_last_;
  ClockCheck clock_;  // whether the prior can scale the last step by the scans' stamps
  std::optional<Pose2> last_drawn_;
  std::vector<DrawnScan> drawn_;
  std::optional<ScanMap> live_map_;
  ScanMap empty_map_;
  TrackingCounts counts_;
  HectorCounts hector_counts_;
  int poor_in_a_row_ = 0;
};

}  // namespace slamnav::mapper
