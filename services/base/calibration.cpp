#include "calibration.hpp"

#include <cmath>

namespace slamnav::base {

Circumferences circumferences_from_straight_run(const WheelTurns& delta, double distance_m) {
  if (!(distance_m > 0.0)) throw std::invalid_argument("the driven distance must be > 0 m");
  if (!(delta.left > 0.0) || !(delta.right > 0.0)) {
    throw std::invalid_argument(
        "both wheels must have turned forward (check the directions in the config)");
  }
  return {distance_m / delta.left, distance_m / delta.right};
}

double wheelbase_from_spins(const WheelTurns& delta, const Circumferences& c, double full_turns) {
  if (full_turns == 0.0) throw std::invalid_argument("the number of turns must not be 0");
  const double left_m = delta.left * c.left;
  const double right_m = delta.right * c.right;
  const double wheelbase = (right_m - left_m) / (2.0 * M_PI * full_turns);
  if (!(wheelbase > 0.0)) {
    throw std::invalid_argument(
        "the wheels did not turn in opposite senses matching the spin direction");
  }
  return wheelbase;
}

}  // namespace slamnav::base
