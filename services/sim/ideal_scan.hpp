#pragma once
// A scan of a world from one pose, all samples at once (no motion, dropout or jitter: those
// are the Simulation's), for tests and benchmarks: samples evenly over a clockwise revolution,
// range 0 where nothing is within range_max, Gaussian range noise.
#include <random>

#include "slamnav/common/laser_scan.hpp"
#include "world.hpp"

namespace slamnav::sim {

LaserScan ideal_scan(const World& world, const Pose2& pose, int samples, double noise,
                     std::mt19937& rng, const Circle* extra = nullptr);

}  // namespace slamnav::sim
