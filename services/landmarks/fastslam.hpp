#pragma once
// FastSLAM 1.0 and 2.0: particles over the robot's path, each with its own landmark map of
// 2 x 2 EKFs. Maps are shared between particles copy-on-write at two levels (the list of
// landmark pointers, and each landmark), so a resample copies pointers, not maps, and an
// update copies only the landmarks it changes.
#include <memory>
#include <random>
#include <vector>

#include "landmark_slam.hpp"

namespace slamnav::landmarks {

using LandmarkList = std::vector<std::shared_ptr<const Landmark>>;

struct Particle {
  Pose2 pose;
  std::shared_ptr<const LandmarkList> map = std::make_shared<const LandmarkList>();
  double log_weight = 0.0;
  // A list this particle alone holds (copied first when shared).
  LandmarkList& own_map();
};

class FastSlam : public LandmarkSlam {
 public:
  FastSlam(const FilterConfig& config, int version);
  Estimate update(const std::vector<Observation>& observations) override;
  std::vector<Landmark> landmarks() const override;

  const std::vector<Particle>& particles() const { return particles_; }
  std::vector<Particle>& particles() { return particles_; }
  // Resamples by the configured rule (Neff-adaptive may keep them); true when it did.
  bool resample();
  int resample_count() const { return resamples_; }

 private:
  struct Match {
    int index = -1;  // into the particle's map; -1 = a new landmark
    double likelihood = 0.0;
  };
  Match associate(const Particle& p, const Observation& o, const Eigen::Matrix3d* pose_cov) const;
  void update_particle_v1(Particle& p, const Pose2& increment, const std::vector<Observation>& obs,
                          std::vector<int>& ids);
  void update_particle_v2(Particle& p, const Pose2& increment, const std::vector<Observation>& obs,
                          std::vector<int>& ids);
  void update_landmark(Particle& p, int index, const Observation& o);
  int add_landmark(Particle& p, const Observation& o);
  size_t best() const;

  FilterConfig config_;
  int version_;
  MotionModel motion_;
  std::mt19937 rng_;
  std::vector<Particle> particles_;
  int next_id_ = 0;
  int resamples_ = 0;
};

}  // namespace slamnav::landmarks
