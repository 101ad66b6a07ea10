#pragma once
// The semi-real benchmark's odometry: carmen-corrected logs have real scans and a corrected
// trajectory but no raw odometry, so odometry is rebuilt from the reference increments with
// seeded noise. Noise model (per increment between consecutive odometry readings, in the
// robot frame; d = translation length, a = |rotation|):
//   translation: the increment's (dx, dy) scaled by (1 + N(0, trans_per_m)) plus N(0, trans_per_rad
//   * a) along rotation:    dtheta + N(0, rot_per_rad * a + rot_per_m * d)
// so drift grows with distance driven and turned, as wheel odometry does.
#include <cstdint>

#include "dataset.hpp"
#include "slamnav/common/config.hpp"

namespace slamnav::eval {

struct OdometryNoise {
  bool enabled = false;
  int seed = 1;
  double trans_per_m = 0.05;    // relative translation error (sigma per metre travelled)
  double trans_per_rad = 0.01;  // m of translation error per rad turned
  double rot_per_rad = 0.05;    // rad of rotation error per rad turned
  double rot_per_m = 0.02;      // rad of rotation error per metre travelled

  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("seed", seed, config::non_negative<int>());
    v("trans_per_m", trans_per_m, config::in_range(0.0, 1.0));
    v("trans_per_rad", trans_per_rad, config::in_range(0.0, 1.0));
    v("rot_per_rad", rot_per_rad, config::in_range(0.0, 1.0));
    v("rot_per_m", rot_per_m, config::in_range(0.0, 1.0));
  }
};

// Replaces every odometry reading's pose by noisy dead reckoning of the increments between
// the original poses. The same seed gives the same odometry.
void add_odometry_noise(Dataset& dataset, const OdometryNoise& noise);

}  // namespace slamnav::eval
