#include "odometry_noise.hpp"

#include <cmath>
#include <random>

namespace slamnav::eval {

void add_odometry_noise(Dataset& dataset, const OdometryNoise& noise) {
  if (!noise.enabled) return;
  std::mt19937 rng(static_cast<uint32_t>(noise.seed));
  std::normal_distribution<double> gauss(0.0, 1.0);
  bool first = true;
  Pose2 previous_original, noisy;
  for (auto& e : dataset.events) {
    if (e.kind != Event::Kind::kOdometry) continue;
    const Pose2 original = e.odometry.pose;
    if (first) {
      noisy = original;
      first = false;
    } else {
      const Pose2 step = between(previous_original, original);
      const double d = std::hypot(step.x, step.y);
      const double a = std::abs(step.theta);
      const double scale = 1.0 + noise.trans_per_m * gauss(rng);
      const double along = noise.trans_per_rad * a * gauss(rng);
      const double heading = d > 1e-9 ? std::atan2(step.y, step.x) : 0.0;
      const Pose2 noisy_step(
          step.x * scale + along * std::cos(heading), step.y * scale + along * std::sin(heading),
          step.theta + (noise.rot_per_rad * a + noise.rot_per_m * d) * gauss(rng));
      noisy = noisy * noisy_step;
    }
    previous_original = original;
    e.odometry.pose = noisy;
  }
}

}  // namespace slamnav::eval
