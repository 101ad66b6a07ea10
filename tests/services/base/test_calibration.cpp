#include <gtest/gtest.h>

#include <cmath>

#include "base/calibration.hpp"

using namespace slamnav::base;

TEST(Calibration, StraightRunGivesEachCircumference) {
  // 10 m with the thesis's wheels (501 / 496 mm): 19.96 and 20.16 turns.
  const auto c = circumferences_from_straight_run({10.0 / 0.501, 10.0 / 0.496}, 10.0);
  EXPECT_NEAR(c.left, 0.501, 1e-12);
  EXPECT_NEAR(c.right, 0.496, 1e-12);
  EXPECT_THROW(circumferences_from_straight_run({-20, 20}, 10.0), std::invalid_argument);
}

TEST(Calibration, SpinsGiveTheWheelbase) {
  const Circumferences c{0.501, 0.496};
  const double b = 0.52;
  const double travel = 10 * 2 * M_PI * b / 2;  // each wheel, 10 turns
  EXPECT_NEAR(wheelbase_from_spins({-travel / c.left, travel / c.right}, c, 10.0), b, 1e-12);
  EXPECT_NEAR(wheelbase_from_spins({travel / c.left, -travel / c.right}, c, -10.0), b, 1e-12);
  EXPECT_THROW(wheelbase_from_spins({travel, travel}, c, 10.0), std::invalid_argument);
}
