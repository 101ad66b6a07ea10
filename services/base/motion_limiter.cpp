#include "motion_limiter.hpp"

#include <algorithm>
#include <cmath>
#include "slamnav/common/time_units.hpp"

namespace slamnav::base {
namespace {
double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}
}  // namespace

void MotionLimiter::command(double v, double omega, int64_t utime) {
  // NaN from a broken sender means "stop", never "keep going".
  target_v_ = std::isfinite(v) ? std::clamp(v, -limits_.max_speed, limits_.max_speed) : 0.0;
  target_omega_ =
      std::isfinite(omega) ? std::clamp(omega, -limits_.max_omega, limits_.max_omega) : 0.0;
  last_command_utime_ = utime;
  have_command_ = true;
}

MotionOutput MotionLimiter::step(int64_t utime) {
  MotionOutput out;
  const double dt = stepped_ ? std::max(0.0, to_seconds(utime - last_step_utime_)) : 0.0;
  last_step_utime_ = utime;
  stepped_ = true;
  if (lost_) {
    out.stop_reason = "localisation lost";
  } else if (!have_command_) {
    out.stop_reason = "no command yet";
  } else if (to_seconds(utime - last_command_utime_) > limits_.command_timeout) {
    out.stop_reason = "command timeout";
  }
  if (!out.stop_reason.empty()) {
    v_ = 0.0;
    omega_ = 0.0;
    return out;
  }
  v_ = approach(v_, target_v_, limits_.max_accel * dt);
  omega_ = approach(omega_, target_omega_, limits_.max_alpha * dt);
  out.v = v_;
  out.omega = omega_;
  return out;
}

WheelSpeeds to_wheel_speeds(double v, double omega, double wheelbase) {
  return {v - omega * wheelbase / 2.0, v + omega * wheelbase / 2.0};
}

}  // namespace slamnav::base
