#pragma once
// What the landmark service and the offline runner run: odometry by time, corners from each
// scan, the filter updated with the odometry at the scan's own time.
#include <memory>
#include <set>

#include "corner_extractor.hpp"
#include "landmark_slam.hpp"
#include "slamnav/common/odometry_buffer.hpp"

namespace slamnav::landmarks {

// What became of the observations of a run: matched to a known landmark, made a new one, or
// left out (no association passed the gate).
struct ObservationCounts {
  long associated = 0;
  long new_landmarks = 0;
  long rejected = 0;
};

struct TrackerUpdate {
  Estimate estimate;
  std::vector<Observation> observations;
};

class LandmarkTracker {
 public:
  explicit LandmarkTracker(const LandmarkSlamConfig& config)
      : config_(config), extractor_(config.extraction), slam_(make_landmark_slam(config.filter)) {}

  void on_odometry(int64_t utime, const Pose2& pose) { odometry_.push(utime, pose); }
  TrackerUpdate on_scan(const LaserScan& scan) {
    return on_observations(scan.utime, extractor_.extract(scan).corners);
  }
  // Observations from elsewhere (a dataset's own landmark detector).
  TrackerUpdate on_observations(int64_t utime, std::vector<Observation> observations) {
    if (const auto pose = odometry_.at(utime)) slam_->on_odometry(*pose);
    TrackerUpdate update{slam_->update(observations), std::move(observations)};
    count(update.estimate);
    return update;
  }
  const ObservationCounts& counts() const { return counts_; }
  std::vector<Landmark> landmarks() const { return slam_->landmarks(); }
  const LandmarkSlamConfig& config() const { return config_; }

 private:
  void count(const Estimate& estimate) {
    for (const int id : estimate.associations) {
      if (id < 0) {
        ++counts_.rejected;
      } else if (known_.insert(id).second) {
        ++counts_.new_landmarks;
      } else {
        ++counts_.associated;
      }
    }
  }

  LandmarkSlamConfig config_;
  CornerExtractor extractor_;
  std::unique_ptr<LandmarkSlam> slam_;
  OdometryBuffer odometry_;
  ObservationCounts counts_;
  std::set<int> known_;
};

}  // namespace slamnav::landmarks
