#pragma once
#include <string>

#include "motion_limiter.hpp"
#include "slamnav/common/config.hpp"

namespace slamnav::base {

struct BaseConfig {
  std::string device = "/dev/ttyACM0";
  int baud = 115200;
  bool use_checksum = true;
  double reply_timeout =
      0.05;            // s per request (an ODrive answers in ~1 ms; only failures wait this)
  double rate = 50.0;  // Hz of encoder reads and odometry (>= 50)
  double reconnect_period = 1.0;  // s between attempts while the ODrive is missing
  int max_missed_reads = 10;      // consecutive failed reads before reconnecting
  // m/s no wheel reaches: an encoder reading implying more is an answer taken for another's
  // (a late reply to a timed-out request; the ASCII protocol has no request ids).
  double max_wheel_speed = 5.0;
  // Wheels: hoverboard hub motors, 90 hall states per revolution.
  int left_axis = 0;
  int right_axis = 1;
  int left_direction = 1;             // +1 or -1: motor turns per forward wheel turn
  int right_direction = -1;           // mirrored mounting
  double left_circumference = 0.501;  // m (calibrated, see slamnav-base-calibrate)
  double right_circumference = 0.496;
  double wheelbase = 0.52;       // m (calibrated by in-place spins)
  double odrive_watchdog = 0.5;  // s, the ODrive's own axis watchdog; 0 = off
  // s between checks that both axes are still in closed-loop control (a tripped watchdog or a
  // motor error idles an axis; the driver clears the error and re-enters, and reports it)
  double axis_check_period = 0.5;
  bool stop_when_lost = true;  // zero velocity while POSE_ESTIMATE says lost
  MotionLimits limits;

  template <class V>
  void visit(V& v) {
    v("device", device);
    v("baud", baud, config::positive<int>());
    v("use_checksum", use_checksum);
    v("reply_timeout", reply_timeout, config::in_range(0.001, 1.0));
    v("rate", rate, config::in_range(50.0, 1000.0));
    v("reconnect_period", reconnect_period, config::in_range(0.05, 60.0));
    v("max_missed_reads", max_missed_reads, config::in_range(1, 1000));
    v("max_wheel_speed", max_wheel_speed, config::in_range(0.1, 100.0));
    v("left_axis", left_axis, config::in_range(0, 1));
    v("right_axis", right_axis, config::in_range(0, 1));
    v("left_direction", left_direction, direction());
    v("right_direction", right_direction, direction());
    v("left_circumference", left_circumference, config::in_range(0.05, 5.0));
    v("right_circumference", right_circumference, config::in_range(0.05, 5.0));
    v("wheelbase", wheelbase, config::in_range(0.05, 5.0));
    v("odrive_watchdog", odrive_watchdog, config::in_range(0.0, 10.0));
    v("axis_check_period", axis_check_period, config::in_range(0.05, 60.0));
    v("stop_when_lost", stop_when_lost);
    v.section("limits", limits);
  }

 private:
  static config::Check<int> direction() {
    return [](const int& d) {
      return d == 1 || d == -1 ? std::string{} : std::string("must be 1 or -1");
    };
  }
};

}  // namespace slamnav::base
