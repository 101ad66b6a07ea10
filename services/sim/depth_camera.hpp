#pragma once
// A simulated depth camera on the robot: each pixel's ray cast in 3D against the world's walls
// (kWallHeight tall), poles, the walking person, its solids (table tops, low boxes) and the
// floor, giving the z-depth in millimetres with noise growing with its square. Seeded apart
// from the rest of the simulation. A map_server world's walls are not drawn (they have no
// height): its frames see the floor and the solids only.
#include <cstdint>
#include <random>

#include "sim_config.hpp"
#include "slamnav/common/depth_image.hpp"
#include "slamnav/common/pose2.hpp"
#include "world.hpp"

namespace slamnav::sim {

class DepthCamera {
 public:
  DepthCamera(const DepthCameraConfig& config, int seed);

  // True when a frame fell due at `utime` (then in `out`), seen from the robot at `pose`, as a
  // camera driver would send it (the mount from the config).
  bool sample(int64_t utime, const World& world, const Pose2& pose, const Circle* person,
              DepthImage& out);
  // The frame from `pose` without noise.
  DepthImage render(const World& world, const Pose2& pose, const Circle* person) const;
  const DepthCameraConfig& config() const { return config_; }

 private:
  // The z-depth (m) of the first surface along pixel (u, v)'s ray, or 0 for none in range.
  double pixel_depth(const World& world, const Pose2& pose, const Circle* person, int u,
                     int v) const;
  DepthImage empty_frame() const;

  DepthCameraConfig config_;
  double focal_;
  std::mt19937 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  int64_t period_us_;
  int64_t next_us_ = 0;
};

}  // namespace slamnav::sim
