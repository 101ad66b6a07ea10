#pragma once
// The thesis's two calibration procedures, as arithmetic on encoder readings:
//  - drive a measured distance (10 m) straight: each wheel's circumference;
//  - spin in place a counted number of full turns (10): the effective wheelbase.
#include <stdexcept>

namespace slamnav::base {

struct WheelTurns {
  double left = 0.0;  // wheel turns, forward positive (motor direction already applied)
  double right = 0.0;
};

struct Circumferences {
  double left = 0.0;  // m
  double right = 0.0;
};

// Both wheels covered `distance_m`; each wheel's circumference is distance / turns.
Circumferences circumferences_from_straight_run(const WheelTurns& delta, double distance_m);

// The robot turned `full_turns` times counter-clockwise (negative: clockwise) in place.
// Each wheel travelled turns * circumference; the wheelbase is their difference / (2 pi N).
double wheelbase_from_spins(const WheelTurns& delta, const Circumferences& c, double full_turns);

}  // namespace slamnav::base
