#pragma once
// What the landmark service and the offline runner run: odometry by time, corners from each
// scan, the filter updated with the odometry at the scan's own time.
#include <memory>

#include "corner_extractor.hpp"
#include "landmark_slam.hpp"
#include "slamnav/common/odometry_buffer.hpp"

namespace slamnav::landmarks {

struct TrackerUpdate {
  Estimate estimate;
  std::vector<Observation> observations;
};

class LandmarkTracker {
 public:
  explicit LandmarkTracker(const LandmarkSlamConfig& config)
      : config_(config), extractor_(config.extraction), slam_(make_landmark_slam(config.filter)) {}

  void on_odometry(int64_t utime, const Pose2& pose) { odometry_.push(utime, pose); }
  TrackerUpdate on_scan(const LaserScan& scan) { return on_observations(scan.utime, extractor_.extract(scan).corners); }
  // Observations from elsewhere (a dataset's own landmark detector).
  TrackerUpdate on_observations(int64_t utime, std::vector<Observation> observations) {
    if (const auto pose = odometry_.at(utime)) slam_->on_odometry(*pose);
    return {slam_->update(observations), std::move(observations)};
  }
  std::vector<Landmark> landmarks() const { return slam_->landmarks(); }
  const LandmarkSlamConfig& config() const { return config_; }

 private:
  LandmarkSlamConfig config_;
  CornerExtractor extractor_;
  std::unique_ptr<LandmarkSlam> slam_;
  OdometryBuffer odometry_;
};

}  // namespace slamnav::landmarks
