#pragma once
// slamnav-odometry's settings: the filter's (at the top, fusion_config.hpp) and the visual
// odometry's (section `visual_odometry`, off unless a depth camera publishes DEPTH_IMAGE).
#include "fusion_config.hpp"
#include "visual_odometry.hpp"

namespace slamnav::odometry {

struct OdometryServiceConfig {
  FusionConfig fusion;
  VisualOdometryConfig visual_odometry;
  template <class V>
  void visit(V& v) {
    fusion.visit(v);
    v.section("visual_odometry", visual_odometry);
  }
};

}  // namespace slamnav::odometry
