#pragma once
#include <string>

#include "landmark_config.hpp"

namespace slamnav::landmarks {

struct LandmarkServiceConfig {
  // One localiser drives the robot: run beside the mapper, publish elsewhere (docs/channels.md).
  std::string pose_channel = "POSE_ESTIMATE";
  LandmarkSlamConfig landmarks;
  template <class V>
  void visit(V& v) {
    v("pose_channel", pose_channel);
    v.section("landmarks", landmarks);
  }
};

}  // namespace slamnav::landmarks
