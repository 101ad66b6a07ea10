#pragma once
// Groups measurements into one LaserScan per revolution, drops invalid returns, decimates.
#include <cstdint>
#include <string>
#include <vector>

#include "rplidar_protocol.hpp"
#include "slamnav/common/laser_scan.hpp"

namespace slamnav::rplidar {

struct AssemblerConfig {
  float range_min = 0.15f;  // m; shorter returns are dropped (RPLIDAR A3 minimum)
  float range_max = 25.0f;  // m; longer returns are dropped
  int decimation = 1;       // keep every Nth valid sample (1 = all)
  int min_quality = 0;      // drop samples below this quality (0..255)
  int min_samples = 10;     // a revolution with fewer valid samples is not published
  // us between samples in the scan mode (the device's LIDAR_CONF). The measurements of one read
  // are back-dated from its time at this period: a reader that was late (the host busy) gets
  // several revolutions in one read, and they keep their own times. 0: all at the read's time.
  double us_per_sample = 0.0;
  std::string sensor = "rplidar_a3";
  Pose2 mount;  // sensor pose on the robot
};

struct AssemblerStats {
  uint64_t revolutions = 0;  // published
  uint64_t too_sparse = 0;   // revolutions dropped for min_samples
  uint64_t invalid = 0;      // samples dropped (no return, out of range, low quality)
};

class ScanAssembler {
 public:
  explicit ScanAssembler(AssemblerConfig config) : config_(std::move(config)) {}

  // Measurements read at `utime` (us, node clock), the last of them just arrived. Completed
  // revolutions are appended.
  void add(const std::vector<Measurement>& measurements, int64_t utime,
           std::vector<LaserScan>& done);
  const AssemblerStats& stats() const { return stats_; }

 private:
  void finish_revolution(int64_t utime, std::vector<LaserScan>& done);
  void begin_revolution(int64_t utime);

  AssemblerConfig config_;
  AssemblerStats stats_;
  LaserScan current_;
  bool started_ = false;  // samples before the first revolution start are a partial turn
  int64_t valid_in_revolution_ = 0;
  int64_t last_sample_utime_ = INT64_MIN;  // back-dated times never go before it
};

// Wire angle (clockwise degrees) to the scan's convention (counter-clockwise radians).
float wire_angle_to_ccw_rad(float clockwise_deg);

}  // namespace slamnav::rplidar
