#pragma once
// Talks to an ODrive over its ASCII protocol: request/response with a timeout per request,
// robust to partial lines, garbage and missing replies.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "odrive_ascii.hpp"
#include "slamnav/common/serial_port.hpp"

namespace slamnav::odrive {

struct AxisFeedback {
  double position_turns = 0.0;
  double velocity_turns_s = 0.0;
};

struct ClientStats {
  uint64_t requests = 0;
  uint64_t timeouts = 0;   // no (valid) reply in time
  uint64_t bad_lines = 0;  // wrong checksum, unparsable reply
};

class OdriveClient {
 public:
  OdriveClient(SerialPort& port, double reply_timeout_s, bool use_checksum);

  // Sends a command that has no reply (v, w, u).
  void send(const std::string& command);
  // Sends a command and returns its one-line reply, or nullopt on timeout / bad reply.
  // Throws SerialError when the device went away.
  std::optional<std::string> query(const std::string& command);

  std::optional<AxisFeedback> feedback(int axis);                  // "f <axis>"
  std::optional<double> read_number(const std::string& property);  // "r <property>"
  void set_velocity(int axis, double turns_s);                     // "v <axis> <vel> 0"
  void write(const std::string& property, const std::string& value);

  // The replies may be out of step with the requests: the next request first discards
  // whatever arrives within one reply timeout.
  void resync() { stale_possible_ = true; }

  const ClientStats& stats() const { return stats_; }

 private:
  void drain_stale_input();

  SerialPort& port_;
  int timeout_ms_;
  bool use_checksum_;
  LineSplitter splitter_;
  std::vector<std::string> lines_;
  bool stale_possible_ = false;  // a timed-out request may still be answered late
  ClientStats stats_;
};

}  // namespace slamnav::odrive
