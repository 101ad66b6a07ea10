#pragma once
// GMapping (Grisetti, Stachniss, Burgard 2007) as a plain library: a Rao-Blackwellised particle
// filter whose particles each carry a trajectory and a grid map (docs/mapper.md, "GMapping").
// At each update (after linear_update m or angular_update rad of odometry) every particle
// draws its motion from the odometry model, hill-climbs its scan into its own map, draws its
// pose from the improved proposal around the match and is weighed by the observation
// likelihood; the filter resamples when N_eff is low, and each particle then draws the scan
// into its map. Loops close through the particles whose maps stay consistent. Scans between
// updates are placed by odometry from the last update. Time comes from the inputs only; the
// random draws come from one seeded generator, in particle order, so a run is the same at
// any speed and with any number of threads.
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "gmapping_matcher.hpp"
#include "mapper.hpp"

namespace slamnav::mapper {

struct GmappingCounts {
  long updates = 0;
  long resamples = 0;
  long matches_refused = 0;  // particle matches scoring no more than min_score
  long draws_refused = 0;    // particle scans not drawn: the pose lies beyond what a map holds
};
std::map<std::string, long> to_map(const GmappingCounts& counts);

class GmappingMapper {
 public:
  explicit GmappingMapper(const MapperConfig& config, LiveMap live = LiveMap::kOff);
  ~GmappingMapper();
  GmappingMapper(GmappingMapper&&) noexcept;
  GmappingMapper& operator=(GmappingMapper&&) noexcept;

  void on_odometry(int64_t utime, const Pose2& odometry_pose);
  // The best particle's pose at the scan.
  ScanUpdate on_scan(const LaserScan& scan);

  // Every scan's pose on the best particle's trajectory, in the order the scans came.
  std::vector<Pose2> scan_poses() const;
  // The best particle's update scans drawn as the ICP mapper draws its map.
  ScanMap render() const;
  // With LiveMap::kOn the best particle's map (render(), kept up to date at each update);
  // otherwise an empty map until render() is asked for.
  const ScanMap& map() const;
  // map.cells, map_from_odom.txt, the visual and pathing maps (Mapper::save) of the best
  // particle. A saved GMapping run cannot be resumed: a map folder holds no particles.
  void save(const std::string& dir,
            const Pose2& odom_from_driver = Pose2()) const;  // Mapper::save's

  const TrackingCounts& counts() const { return counts_; }
  const GmappingCounts& filter_counts() const { return filter_counts_; }
  // The particles' poses and normalised weights, and the N_eff of those weights.
  std::vector<Pose2> particle_poses() const;
  std::vector<double> particle_weights() const;
  // Bytes of every particle's grid (shared patches counted once) and trajectory.
  size_t memory_bytes() const;

 private:
  struct Node;
  struct Particle;
  // An update's scan as drawn into the rendered map: robot frame.
  struct DrawnScan {
    Eigen::Vector2d sensor;
    std::vector<Eigen::Vector2d> points;
  };
  struct ScanRecord {
    long update = 0;  // the filter update it follows (its own when it was one)
    Pose2 offset;     // the odometry motion since that update
  };

  void start(const RangeScan& scan);
  // One filter update with `motion` (odometry since the last update) and the scan.
  void update(const RangeScan& scan, const Pose2& motion);
  // Counts (and warns once of) the particles whose scan was not drawn (`drawn` false).
  void count_draws(const std::vector<char>& drawn, const Pose2& best_pose);
  // Motion model noise (x, y, theta standard deviations) for an odometry step.
  Eigen::Vector3d motion_sigma(const Pose2& motion) const;
  Pose2 sample_motion(const Pose2& from, const Pose2& motion, const Eigen::Vector3d& sigma);
  Pose2 sample(const Proposal& proposal);
  std::vector<double> normalised_weights() const;
  void resample_if_needed();
  size_t best() const;
  // The particle's trajectory nodes, one per update, oldest first.
  std::vector<const Node*> lineage(size_t particle) const;
  void draw(ScanMap& map, const Node& node) const;
  MapConfig drawn_map_config() const;
  void draw_live();
  ScanUpdate scan_update(const LaserScan& scan, const Pose2& prior, bool updated) const;
  // Runs f(i) for every particle on the configured threads.
  template <class F>
  void for_each_particle(const F& f);

  MapperConfig config_;
  LiveMap live_;
  OdometryBuffer odometry_;
  std::mt19937 rng_;
  std::vector<Particle> particles_;
  // The scans of the updates (robot frame), for drawing a particle's map.
  std::vector<std::shared_ptr<const DrawnScan>> update_scans_;
  std::vector<ScanRecord> scans_;
  std::optional<Pose2> last_odometry_;
  ClockCheck clock_;  // whether odometry steps can be judged by the scans' stamps
  int64_t last_scan_utime_ = 0;
  Pose2 since_update_;  // odometry motion since the last update
  Eigen::Vector3d motion_variance_ = Eigen::Vector3d::Zero();  // ... its noise, summed
  double linear_ = 0.0, angular_ = 0.0;
  bool last_matched_ = true;
  double last_quality_ = 1.0;  // the best particle's share of scored beams that hit its map
  std::optional<ScanMap> live_map_;
  std::shared_ptr<const Node> drawn_;  // the newest node live_map_ holds, with its lineage
  ScanMap empty_map_;
  TrackingCounts counts_;
  GmappingCounts filter_counts_;
};

}  // namespace slamnav::mapper
