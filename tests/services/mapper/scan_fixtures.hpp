#pragma once
// Scans of the simulator's analytic worlds, exact or with noise, for the mapper's tests.
#include <cmath>
#include <random>

#include "slamnav/common/laser_scan.hpp"
#include "world.hpp"

namespace slamnav::testing {

inline LaserScan scan_of(const sim::World& world, const Pose2& pose, int samples = 650, double noise = 0.0,
                         unsigned seed = 1, const sim::Circle* extra = nullptr) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  LaserScan scan;
  scan.range_min = 0.15f;
  scan.range_max = 25.0f;
  for (int i = 0; i < samples; ++i) {
    const double a = wrap_angle(-2.0 * M_PI * i / samples);
    const auto r = world.cast(pose.translation(), pose.theta + a, scan.range_max, extra);
    const double range = r ? *r + noise * gauss(rng) : 0.0;  // 0: no return
    scan.push_back(static_cast<float>(range), static_cast<float>(a), 200);
  }
  return scan;
}

// A 4 x 3 m room with a pillar: corners and walls in every direction.
inline sim::World test_room() {
  sim::World w;
  w.name = "test_room";
  w.wall(-2.0, -1.5, 2.0, -1.5);
  w.wall(2.0, -1.5, 2.0, 1.5);
  w.wall(2.0, 1.5, -2.0, 1.5);
  w.wall(-2.0, 1.5, -2.0, -1.5);
  w.box(0.8, 0.4, 1.1, 0.7);
  w.box(-1.4, -1.0, -1.0, -0.8);
  return w;
}

}  // namespace slamnav::testing
