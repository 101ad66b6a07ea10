#include "scan_assembler.hpp"

#include <algorithm>
#include <cmath>
#include "slamnav/common/time_units.hpp"

namespace slamnav::rplidar {

float wire_angle_to_ccw_rad(float clockwise_deg) {
  return static_cast<float>(wrap_angle(-static_cast<double>(clockwise_deg) * M_PI / 180.0));
}

void ScanAssembler::begin_revolution(int64_t utime) {
  current_.clear();
  current_.utime = utime;
  current_.sensor = config_.sensor;
  current_.range_min = config_.range_min;
  current_.range_max = config_.range_max;
  current_.sensor_pose = config_.mount;
  valid_in_revolution_ = 0;
  started_ = true;
}

void ScanAssembler::finish_revolution(int64_t utime, std::vector<LaserScan>& done) {
  if (static_cast<int>(current_.size()) < config_.min_samples) {
    ++stats_.too_sparse;
    return;
  }
  current_.scan_duration = static_cast<float>(to_seconds(utime - current_.utime));
  ++stats_.revolutions;
  done.push_back(current_);
}

void ScanAssembler::add(const std::vector<Measurement>& measurements, int64_t utime,
                        std::vector<LaserScan>& done) {
  const auto n = static_cast<int64_t>(measurements.size());
  for (int64_t i = 0; i < n; ++i) {
    const Measurement& m = measurements[static_cast<size_t>(i)];
    const int64_t t = std::max(
        last_sample_utime_, utime - static_cast<int64_t>(std::llround(
                                        static_cast<double>(n - 1 - i) * config_.us_per_sample)));
    last_sample_utime_ = t;
    if (m.start) {
      if (started_) finish_revolution(t, done);
      begin_revolution(t);
    }
    if (!started_) continue;
    const float range = m.distance_mm * 1e-3f;
    if (m.distance_mm <= 0.0f || range < config_.range_min || range > config_.range_max ||
        m.quality < config_.min_quality) {
      ++stats_.invalid;
      continue;
    }
    if (valid_in_revolution_++ % config_.decimation != 0) continue;
    current_.push_back(range, wire_angle_to_ccw_rad(m.angle_deg), m.quality);
  }
}

}  // namespace slamnav::rplidar
