#include "odometry_noise.hpp"

#include <cmath>
#include <random>

namespace slamnav::eval {
namespace {

// The mild profile's white noise on one increment.
class WhiteNoise {
 public:
  explicit WhiteNoise(const OdometryNoise& noise)
      : noise_(noise), rng_(static_cast<uint32_t>(noise.seed)) {}
  Pose2 apply(const Pose2& step) {
    const double d = std::hypot(step.x, step.y);
    const double a = std::abs(step.theta);
    const double scale = 1.0 + noise_.trans_per_m * gauss_(rng_);
    const double along = noise_.trans_per_rad * a * gauss_(rng_);
    const double heading = d > 1e-9 ? std::atan2(step.y, step.x) : 0.0;
    return Pose2(step.x * scale + along * std::cos(heading),
                 step.y * scale + along * std::sin(heading),
                 step.theta + (noise_.rot_per_rad * a + noise_.rot_per_m * d) * gauss_(rng_));
  }

 private:
  const OdometryNoise& noise_;
  std::mt19937 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
};

// The realistic profile's systematic errors and slips, from a stream of its own so that the
// mild profile's draws stay the same.
class WheelErrors {
 public:
  explicit WheelErrors(const OdometryNoise& noise)
      : noise_(noise), rng_(static_cast<uint32_t>(noise.seed) * 2654435761u + 1u) {
    left_ = noise.wheel_radius_error * gauss_(rng_);
    right_ = noise.wheel_radius_error * gauss_(rng_);
    base_ = noise.wheelbase_error * gauss_(rng_);
  }
  // The increment as encoders on wheels of the wrong radii, read with the wrong wheelbase, count
  // it: the true wheel arcs d -+ b a / 2 scaled by each radius error, recombined with b (1 + eb).
  Pose2 apply(const Pose2& step) {
    const double d = std::hypot(step.x, step.y);
    const double forward = step.x >= 0.0 ? 1.0 : -1.0;
    const double b = noise_.wheelbase;
    const double left = (forward * d - b * step.theta / 2.0) * (1.0 + left_);
    const double right = (forward * d + b * step.theta / 2.0) * (1.0 + right_);
    const double counted_d = std::abs(left + right) / 2.0;
    const double counted_theta = (right - left) / (b * (1.0 + base_));
    const double scale = d > 1e-9 ? counted_d / d : 1.0;
    Pose2 counted(step.x * scale, step.y * scale, counted_theta);
    if (slip_(d)) {
      counted.theta += noise_.slip_heading * gauss_(rng_);
      const double jump = noise_.slip_distance * gauss_(rng_);
      counted.x += jump * std::cos(counted.theta);
      counted.y += jump * std::sin(counted.theta);
    }
    return counted;
  }
  // Scans a stall starting now lasts: 0 for none.
  int stall_scans() {
    if (uniform_(rng_) >= noise_.stalls_per_scan) return 0;
    return std::uniform_int_distribution<int>(2, noise_.stall_scans_max)(rng_);
  }

 private:
  bool slip_(double d) { return uniform_(rng_) < noise_.slips_per_m * d; }
  const OdometryNoise& noise_;
  std::mt19937 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  double left_ = 0.0, right_ = 0.0, base_ = 0.0;
};

}  // namespace

void add_odometry_noise(Dataset& dataset, const OdometryNoise& noise) {
  if (!noise.enabled) return;
  const bool realistic = noise.profile == "realistic";
  WhiteNoise white(noise);
  WheelErrors wheels(noise);
  bool first = true;
  Pose2 previous_original, noisy;
  int stalled_scans = 0;  // scans left in the current stall
  Pose2 stalled_at;
  for (auto& e : dataset.events) {
    if (realistic && e.kind == Event::Kind::kScan) {
      if (stalled_scans > 0) {
        --stalled_scans;
      } else if (const int n = wheels.stall_scans(); n > 0) {
        stalled_scans = n;
        stalled_at = noisy;
      }
    }
    if (e.kind != Event::Kind::kOdometry) continue;
    const Pose2 original = e.odometry.pose;
    if (first) {
      noisy = original;
      first = false;
    } else {
      const Pose2 step = between(previous_original, original);
      noisy = noisy * white.apply(realistic ? wheels.apply(step) : step);
    }
    previous_original = original;
    e.odometry.pose = stalled_scans > 0 ? stalled_at : noisy;
  }
}

}  // namespace slamnav::eval
