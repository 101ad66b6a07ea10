#include "slamnav/common/lcm_convert.hpp"

#include <stdexcept>

namespace slamnav {

laser_scan_t to_message(const LaserScan& scan) {
  laser_scan_t msg;
  msg.utime = scan.utime;
  msg.sensor = scan.sensor;
  msg.scan_duration = scan.scan_duration;
  msg.range_min = scan.range_min;
  msg.range_max = scan.range_max;
  msg.sensor_x = scan.sensor_pose.x;
  msg.sensor_y = scan.sensor_pose.y;
  msg.sensor_theta = scan.sensor_pose.theta;
  msg.nsamples = static_cast<int32_t>(scan.size());
  msg.ranges = scan.ranges;
  msg.angles = scan.angles;
  msg.quality = scan.quality;
  return msg;
}

LaserScan from_message(const laser_scan_t& msg) {
  const auto n = static_cast<size_t>(msg.nsamples);
  if (msg.nsamples < 0 || msg.ranges.size() != n || msg.angles.size() != n ||
      msg.quality.size() != n) {
    throw std::invalid_argument("laser_scan_t: nsamples " + std::to_string(msg.nsamples) +
                                " disagrees with the arrays");
  }
  LaserScan scan;
  scan.utime = msg.utime;
  scan.sensor = msg.sensor;
  scan.scan_duration = msg.scan_duration;
  scan.range_min = msg.range_min;
  scan.range_max = msg.range_max;
  scan.sensor_pose = {msg.sensor_x, msg.sensor_y, msg.sensor_theta};
  scan.ranges = msg.ranges;
  scan.angles = msg.angles;
  scan.quality = msg.quality;
  return scan;
}

}  // namespace slamnav
