#pragma once
// The semi-real benchmark's odometry: carmen-corrected logs have real scans and a corrected
// trajectory but no raw odometry, so odometry is rebuilt from the reference increments with
// seeded noise. Two profiles (docs/evaluation.md):
//  - "mild": white noise per increment between consecutive odometry readings, in the robot
//    frame (d = translation length, a = |rotation|):
//      translation: the increment's (dx, dy) scaled by (1 + N(0, trans_per_m)) plus
//                   N(0, trans_per_rad * a) along the motion
//      rotation:    dtheta + N(0, rot_per_rad * a + rot_per_m * d)
//    so drift grows with distance driven and turned, but averages out over many increments.
//  - "realistic": the same white noise, plus what real wheel odometry does and white noise
//    does not: systematic errors drawn once per run (each wheel's radius and the wheelbase off
//    by a few per mille to per cent, as UMBmark measures on uncalibrated differential drives),
//    occasional slips (a short heading and distance jump) and stalls (the odometry stands still
//    for a few scans, then catches up with the whole motion in one step).
#include <cstdint>
#include <string>

#include "dataset.hpp"
#include "slamnav/common/config.hpp"

namespace slamnav::eval {

struct OdometryNoise {
  bool enabled = false;
  std::string profile = "mild";  // "mild" or "realistic"
  int seed = 1;
  double trans_per_m = 0.05;    // relative translation error (sigma per metre travelled)
  double trans_per_rad = 0.01;  // m of translation error per rad turned
  double rot_per_rad = 0.05;    // rad of rotation error per rad turned
  double rot_per_m = 0.02;      // rad of rotation error per metre travelled
  // realistic profile only
  double wheel_radius_error = 0.005;  // sigma of each wheel's relative radius error
  double wheelbase_error = 0.02;      // sigma of the wheelbase's relative error
  double wheelbase = 0.4;             // m, the nominal wheelbase the errors act through
  double slips_per_m = 0.02;          // expected slips per metre driven
  double slip_heading = 0.05;         // rad, sigma of a slip's heading jump
  double slip_distance = 0.05;        // m, sigma of a slip's distance jump
  double stalls_per_scan = 0.005;     // chance that a stall starts at a scan
  int stall_scans_max = 5;            // a stall lasts 2 .. this many scans

  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("profile", profile, config::one_of({"mild", "realistic"}));
    v("seed", seed, config::non_negative<int>());
    v("trans_per_m", trans_per_m, config::in_range(0.0, 1.0));
    v("trans_per_rad", trans_per_rad, config::in_range(0.0, 1.0));
    v("rot_per_rad", rot_per_rad, config::in_range(0.0, 1.0));
    v("rot_per_m", rot_per_m, config::in_range(0.0, 1.0));
    v("wheel_radius_error", wheel_radius_error, config::in_range(0.0, 0.2));
    v("wheelbase_error", wheelbase_error, config::in_range(0.0, 0.5));
    v("wheelbase", wheelbase, config::in_range(0.05, 5.0));
    v("slips_per_m", slips_per_m, config::in_range(0.0, 10.0));
    v("slip_heading", slip_heading, config::in_range(0.0, 3.2));
    v("slip_distance", slip_distance, config::in_range(0.0, 10.0));
    v("stalls_per_scan", stalls_per_scan, config::in_range(0.0, 1.0));
    v("stall_scans_max", stall_scans_max, config::in_range(2, 1000));
  }
};

// Replaces every odometry reading's pose by noisy dead reckoning of the increments between
// the original poses. The same seed gives the same odometry; the mild profile's odometry does
// not depend on the realistic profile's settings.
void add_odometry_noise(Dataset& dataset, const OdometryNoise& noise);

}  // namespace slamnav::eval
