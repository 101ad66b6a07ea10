#pragma once
// Settings of the odometry fusion filter (odometry_ekf.hpp, docs/odometry.md): how far each
// source is trusted. Standard deviations, SI units.
#include "slamnav/common/config.hpp"

namespace slamnav::odometry {

struct FusionConfig {
  // The gyro: the noise of one reading, how many readings come a second, how fast its bias
  // drifts and how far off it may be before anything was seen.
  double gyro_sigma = 0.003;         // rad/s
  double gyro_rate = 100.0;          // Hz
  double bias_walk = 5e-5;           // rad/s per sqrt(s)
  double initial_bias_sigma = 0.02;  // rad/s
  // The wheels: the heading change of one odometry increment is this uncertain (a hoverboard's
  // hall sensors count 90 steps a turn: 5.8 mm of wheel, 0.012 rad of heading on a 0.5 m base).
  double wheel_turn_sigma = 0.006;  // rad
  // Wheels that do not move do not turn the robot: then their turn is trusted this much, which
  // is what teaches the filter the gyro's bias while standing.
  double standstill_speed = 0.002;      // m/s of each wheel, below which it stands
  double standstill_turn_sigma = 1e-5;  // rad
  // A wheel turn this many sigmas from the gyro's (a slip) is not used, while a gyro reading
  // came within gyro_timeout s; with none the heading follows the wheels alone.
  double gate = 3.0;
  double gyro_timeout = 0.2;  // s
  // With no gyro the heading is the wheels' turns summed, and its uncertainty grows by this
  // much per reading while they move (their counts' noise: the simulator's encoder_noise of
  // 0.5 mm per wheel on a 0.5 m base), so a visual turn weighs by how much better it is.
  double wheel_turn_walk = 0.0014;  // rad per reading
  // A visual turn this exact that the wheels contradict beyond the gate, with no gyro to ask,
  // means a wheel slipped: it is used, and the slip counted.
  double visual_trust_sigma = 0.005;  // rad
  template <class V>
  void visit(V& v) {
    v("gyro_sigma", gyro_sigma, config::in_range(1e-6, 10.0));
    v("gyro_rate", gyro_rate, config::in_range(1.0, 10000.0));
    v("bias_walk", bias_walk, config::in_range(0.0, 1.0));
    v("initial_bias_sigma", initial_bias_sigma, config::in_range(1e-6, 10.0));
    v("wheel_turn_sigma", wheel_turn_sigma, config::in_range(1e-6, 1.0));
    v("standstill_speed", standstill_speed, config::in_range(0.0, 1.0));
    v("standstill_turn_sigma", standstill_turn_sigma, config::in_range(1e-7, 1.0));
    v("gate", gate, config::in_range(1.0, 100.0));
    v("gyro_timeout", gyro_timeout, config::in_range(0.001, 10.0));
    v("wheel_turn_walk", wheel_turn_walk, config::in_range(0.0, 1.0));
    v("visual_trust_sigma", visual_trust_sigma, config::in_range(0.0, 1.0));
  }
};

}  // namespace slamnav::odometry
