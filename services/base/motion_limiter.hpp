#pragma once
// What the base actually drives, whatever it is asked: velocity and acceleration limits, a
// command watchdog, and stops on lost localisation or shutdown. Time comes from the caller.
#include <cstdint>
#include <string>

#include "slamnav/common/config.hpp"

namespace slamnav::base {

struct MotionLimits {
  double max_speed = 0.2;         // m/s
  double max_omega = 1.0;         // rad/s
  double max_accel = 0.5;         // m/s^2
  double max_alpha = 2.0;         // rad/s^2
  double command_timeout = 0.25;  // s without a command before the motors get zero; checked
                                  // at 50 Hz, so zero follows the last command within 0.27 s
  template <class V>
  void visit(V& v) {
    v("max_speed", max_speed, config::in_range(0.0, 5.0));
    v("max_omega", max_omega, config::in_range(0.0, 20.0));
    v("max_accel", max_accel, config::in_range(0.01, 50.0));
    v("max_alpha", max_alpha, config::in_range(0.01, 100.0));
    v("command_timeout", command_timeout, config::in_range(0.01, 5.0));
  }
};

struct MotionOutput {
  double v = 0.0;
  double omega = 0.0;
  std::string stop_reason;  // "" while following commands
};

class MotionLimiter {
 public:
  explicit MotionLimiter(MotionLimits limits) : limits_(limits) {}

  void command(double v, double omega, int64_t utime);
  // Localisation reported lost (or recovered).
  void set_lost(bool lost) { lost_ = lost; }
  // The velocity to drive at `utime`. Stops are immediate; commands are ramped.
  MotionOutput step(int64_t utime);

 private:
  MotionLimits limits_;
  double target_v_ = 0.0;
  double target_omega_ = 0.0;
  int64_t last_command_utime_ = 0;
  bool have_command_ = false;
  bool lost_ = false;
  double v_ = 0.0;
  double omega_ = 0.0;
  int64_t last_step_utime_ = 0;
  bool stepped_ = false;
};

struct WheelSpeeds {
  double left = 0.0;  // m/s
  double right = 0.0;
};
WheelSpeeds to_wheel_speeds(double v, double omega, double wheelbase);

}  // namespace slamnav::base
