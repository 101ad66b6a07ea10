#pragma once
// One session with an RPLIDAR on a serial port: identify it, pick the scan mode, start the
// motor and the scan, then turn the incoming bytes into LaserScans. No LCM; the lidar
// service's main decides when to (re)connect and publishes the scans.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lidar_config.hpp"
#include "rplidar_protocol.hpp"
#include "scan_assembler.hpp"
#include "scan_stream_parser.hpp"
#include "slamnav/common/laser_scan.hpp"
#include "slamnav/common/serial_port.hpp"

namespace slamnav::lidar {

using slamnav::DeviceError;

struct DeviceInfo {
  int model = 0;
  int firmware_major = 0;
  int firmware_minor = 0;
  int hardware = 0;
  std::string serial;  // 32 hex digits
};

struct ScanMode {
  int id = 0;
  std::string name;
  double us_per_sample = 0.0;
  double max_distance_m = 0.0;
  uint8_t answer_type = rplidar::ans::kMeasurement;
};

class RplidarDevice {
 public:
  explicit RplidarDevice(LidarConfig config);

  // Opens the port, checks health, reads info and scan modes, starts motor and scan.
  // Throws SerialError (device missing, permissions) or DeviceError ("no RPLIDAR answered").
  void connect();
  // Stops the scan (best effort) and closes the port.
  void disconnect();
  bool connected() const { return port_.is_open() && parser_ != nullptr; }
  int fd() const { return port_.fd(); }

  // Reads what the port has; scans completed by it get stamped relative to `utime`.
  // Throws SerialError when the device went away.
  void read_available(int64_t utime, std::vector<LaserScan>& out);

  const DeviceInfo& info() const { return info_; }
  const ScanMode& mode() const { return mode_; }
  const std::vector<ScanMode>& modes() const { return modes_; }
  rplidar::StreamStats stream_stats() const;
  rplidar::AssemblerStats assembler_stats() const;
  int64_t last_data_utime() const { return last_data_utime_; }

 private:
  // Sends a request and returns the answer payload of the expected type.
  std::vector<uint8_t> request(uint8_t command, const std::vector<uint8_t>& payload,
                               uint8_t expected_type, const char* what);
  // Reads until a descriptor arrives; returns it (skips bytes before A5 5A).
  rplidar::Descriptor read_descriptor(const char* what);
  std::vector<uint8_t> read_exact(size_t size, const char* what);
  std::optional<std::vector<uint8_t>> lidar_conf(uint32_t type, std::optional<uint16_t> mode);
  void read_scan_modes();
  const ScanMode& choose_mode() const;
  void start_scan(const ScanMode& mode);

  LidarConfig config_;
  SerialPort port_;
  DeviceInfo info_;
  std::vector<ScanMode> modes_;
  int typical_mode_ = 0;
  ScanMode mode_;
  std::unique_ptr<rplidar::ScanStreamParser> parser_;
  std::unique_ptr<rplidar::ScanAssembler> assembler_;
  std::vector<rplidar::Measurement> measurements_;
  std::vector<uint8_t> pending_;  // bytes that came with the scan descriptor
  int64_t last_data_utime_ = 0;
};

std::string describe(const DeviceInfo& info);

}  // namespace slamnav::lidar
