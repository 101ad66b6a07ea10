#pragma once
// The hoverboard base behind an ODrive: wheel encoders in, wheel velocities out. No LCM; the
// base service's main calls it at the configured rate with the node clock's time.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base_config.hpp"
#include "odometry.hpp"
#include "odrive_client.hpp"
#include "slamnav/common/serial_port.hpp"

namespace slamnav::base {

class OdriveBase {
 public:
  explicit OdriveBase(BaseConfig config);

  // Opens the port, checks an ODrive answers, arms its watchdog and enters closed-loop
  // velocity control on both axes. Throws SerialError or DeviceError.
  void connect();
  // Zero velocity and idle (best effort), then close.
  void disconnect();
  bool connected() const { return port_.is_open() && client_.has_value(); }

  // Reads both encoders and integrates odometry at `utime`; nullopt when a read failed.
  // Throws SerialError when the device went away.
  std::optional<WheelOdometry> read_odometry(int64_t utime);
  // Sends wheel velocities for body velocity (v, omega) (already limited by the caller).
  void drive(double v, double omega);
  // Puts an axis that left closed-loop control (watchdog expired, motor error) back into it
  // after clearing its error; one line per axis recovered, saying what it was. Throws
  // SerialError when the device went away, DeviceError when an axis will not re-enter.
  std::vector<std::string> recover_axes();

  int missed_reads() const { return missed_reads_; }
  // Readings dropped for a wheel faster than max_wheel_speed (replies out of step).
  uint64_t implausible_reads() const { return jumps_.rejected(); }
  odrive::ClientStats stats() const { return client_ ? client_->stats() : odrive::ClientStats{}; }

 private:
  double wheel_distance(double turns, int direction, double circumference) const {
    return turns * direction * circumference;
  }

  BaseConfig config_;
  SerialPort port_;
  std::optional<odrive::OdriveClient> client_;
  DiffDriveOdometry odometry_;
  int missed_reads_ = 0;
  bool rebase_ = true;  // after a (re)connect the encoder counts may have restarted
  WheelJumpFilter jumps_;
};

}  // namespace slamnav::base
