#pragma once
// An RPLIDAR A3 on a pseudo-terminal, byte-exact to the serial protocol, for the simulator
// and the tests. It answers requests, spins at rotation_hz and streams the scan answer of the
// requested mode (standard nodes, express, ultra or dense capsules), sampling ranges from a
// RangeSource; faults can be injected at any time.
#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "pseudo_terminal.hpp"

namespace slamnav::emulators {

// What the emulated sensor sees.
class RangeSource {
 public:
  virtual ~RangeSource() = default;
  // Range (m) along `angle` (rad, counter-clockwise in the sensor frame) at `utime`;
  // <= 0 means no return.
  virtual double range(double angle_rad, int64_t utime) = 0;
};

struct EmulatedScanMode {
  int id = 0;
  std::string name;
  double us_per_sample = 250.0;
  double max_distance_m = 12.0;
  uint8_t answer_type = 0x81;
};

// The modes an RPLIDAR A3 reports (firmware 1.2x), plus a dense-capsule mode as later
// firmware reports for Boost.
std::vector<EmulatedScanMode> a3_scan_modes();

struct RplidarEmulatorConfig {
  std::vector<EmulatedScanMode> modes = a3_scan_modes();
  int typical_mode = 3;  // Sensitivity
  double rotation_hz = 10.0;
  double range_min_m = 0.15;
  bool legacy_firmware = false;  // answers no GET_LIDAR_CONF, like an old A1
  uint8_t model = 0x61;          // A3
  uint8_t firmware_major = 1;
  uint8_t firmware_minor = 29;
  uint8_t hardware = 6;
  uint8_t health_status = 0;  // 0 good, 1 warning, 2 error
  uint32_t seed = 1;          // for fault injection
};

struct FaultConfig {
  double garbage_probability = 0.0;  // per frame sent: 1..16 random bytes before it
  double drop_probability = 0.0;     // per frame sent: one of its bytes is lost
  double reply_delay_s = 0.0;        // answers to requests come this late
  bool mute = false;                 // answers nothing and sends no scan data
};

class RplidarEmulator {
 public:
  using Clock = std::function<int64_t()>;  // microseconds; the simulator passes its own

  RplidarEmulator(std::string link_path, RangeSource& source, RplidarEmulatorConfig config = {},
                  Clock clock = {});
  ~RplidarEmulator();
  RplidarEmulator(const RplidarEmulator&) = delete;
  RplidarEmulator& operator=(const RplidarEmulator&) = delete;

  const std::string& device_path() const { return link_path_; }
  void set_faults(const FaultConfig& faults);
  // The device disappears (and comes back as a freshly powered one).
  void unplug();
  void replug();

  bool scanning() const { return scanning_; }
  int motor_pwm() const { return motor_pwm_; }
  uint64_t requests() const { return requests_; }
  uint64_t frames_sent() const { return frames_sent_; }
  uint64_t stop_requests() const { return stop_requests_; }

 private:
  struct Sample {
    double encoder_deg;  // turret angle, clockwise
    uint32_t distance_mm;
    uint8_t offset_q3;  // express angle compensation
  };
  struct DelayedReply {
    int64_t due_us;
    std::vector<uint8_t> bytes;
  };

  void run();
  void handle_input();
  bool parse_request(size_t& pos);
  void handle_request(uint8_t command, const std::vector<uint8_t>& payload);
  void answer_device_info();
  void answer_sample_rate();
  void start_requested_scan(uint8_t command, const std::vector<uint8_t>& payload);
  void answer_lidar_conf(const std::vector<uint8_t>& payload);
  void reply(uint8_t type, uint8_t send_mode, const std::vector<uint8_t>& data);
  void start_scan(const EmulatedScanMode& mode);
  void stream_due_samples();
  void emit_frames();
  void send(std::vector<uint8_t> bytes, bool is_frame);
  void flush_delayed();
  FaultConfig faults();
  Sample take_sample(uint64_t index);

  std::string link_path_;
  RangeSource& source_;
  RplidarEmulatorConfig config_;
  Clock clock_;
  PseudoTerminal pty_;

  std::mutex faults_mutex_;
  FaultConfig faults_;
  std::mt19937 rng_;

  std::vector<uint8_t> rx_;
  std::deque<DelayedReply> delayed_;
  std::atomic<bool> scanning_{false};
  std::atomic<int> motor_pwm_{660};
  EmulatedScanMode mode_;
  int64_t scan_start_us_ = 0;
  uint64_t next_sample_ = 0;
  bool first_frame_ = true;
  double previous_standard_deg_ = 0.0;
  std::deque<Sample> pending_;

  std::atomic<uint64_t> requests_{0};
  std::atomic<uint64_t> frames_sent_{0};
  std::atomic<uint64_t> stop_requests_{0};
  std::atomic<int> plug_request_{0};  // +1 replug, -1 unplug, done by the emulator thread
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace slamnav::emulators
