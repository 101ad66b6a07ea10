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

// A 2 m wide corridor round a 16 x 8 m block (a 52 m loop), with boxes along the walls so that
// no stretch is a featureless corridor.
inline sim::World ring_world() {
  sim::World w;
  w.name = "ring";
  w.wall(-10, -6, 10, -6);
  w.wall(10, -6, 10, 6);
  w.wall(10, 6, -10, 6);
  w.wall(-10, 6, -10, -6);
  w.box(-8, -4, 8, 4);
  for (double x = -7.0; x <= 7.0; x += 3.5) {
    w.box(x, -6.0, x + 0.4, -5.7);
    w.box(x + 1.0, 5.7, x + 1.3, 6.0);
  }
  for (double y = -3.0; y <= 3.0; y += 3.0) {
    w.box(-10.0, y, -9.7, y + 0.5);
    w.box(9.7, y + 1.0, 10.0, y + 1.4);
  }
  return w;
}

}  // namespace slamnav::testing
