#pragma once
// Scans of the simulator's analytic worlds, exact or with noise, for the mapper's tests.
#include <random>

#include "ideal_scan.hpp"
#include "slamnav/common/laser_scan.hpp"
#include "world.hpp"

namespace slamnav::testing {

inline LaserScan scan_of(const sim::World& world, const Pose2& pose, int samples = 650,
                         double noise = 0.0, unsigned seed = 1,
                         const sim::Circle* extra = nullptr) {
  std::mt19937 rng(seed);
  return sim::ideal_scan(world, pose, samples, noise, rng, extra);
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
