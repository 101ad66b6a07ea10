#include "ideal_scan.hpp"

#include <cmath>

namespace slamnav::sim {

LaserScan ideal_scan(const World& world, const Pose2& pose, int samples, double noise,
                     std::mt19937& rng, const Circle* extra) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  LaserScan scan;
  scan.range_min = 0.15f;
  scan.range_max = 25.0f;
  for (int i = 0; i < samples; ++i) {
    const double a = wrap_angle(-2.0 * M_PI * i / samples);
    const auto r = world.cast(pose.translation(), pose.theta + a, scan.range_max, extra);
    scan.push_back(r ? static_cast<float>(*r + noise * gauss(rng)) : 0.0f, static_cast<float>(a),
                   200);
  }
  return scan;
}

}  // namespace slamnav::sim
