#pragma once
// The thesis's SimpleSLAM (3.4.1): one belief; a landmark is fixed where it was first seen;
// an observation within `simple_association` of a landmark is that landmark; the pose is
// corrected by the mean offset between the matched landmarks and where the observations put
// them.
#include "landmark_slam.hpp"

namespace slamnav::landmarks {

class SimpleSlam : public LandmarkSlam {
 public:
  explicit SimpleSlam(const FilterConfig& config) : config_(config) {}
  Estimate update(const std::vector<Observation>& observations) override;
  std::vector<Landmark> landmarks() const override { return landmarks_; }

 private:
  FilterConfig config_;
  Pose2 pose_;
  std::vector<Landmark> landmarks_;
};

}  // namespace slamnav::landmarks
