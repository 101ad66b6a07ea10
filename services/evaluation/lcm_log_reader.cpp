// LCM logs written by lcm-logger or `slamnav-log convert`: laser_scan_t on LIDAR_SCAN and
// wheel_odometry_t on WHEEL_ODOMETRY, in the order and with the times they were recorded.
#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <cstring>

#include "readers.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/common/lcm_convert.hpp"
#include "slamnav/laser_scan_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"

namespace slamnav::eval {

Dataset read_lcm_log(const std::string& path) {
  lcm::LogFile log(path, "r");
  if (!log.good()) throw ReadError(path + ": cannot open as an LCM log");
  Dataset d;
  d.source = path;
  d.format = "lcm";
  size_t index = 0;
  for (const lcm::LogEvent* ev = log.readNextEvent(); ev != nullptr; ev = log.readNextEvent()) {
    ++index;
    ++d.report.lines;
    if (ev->channel == channels::kLidarScan) {
      laser_scan_t msg{};
      if (!decode_exact(ev->data, ev->datalen, msg)) {
        d.report.skip(path, index, "event on LIDAR_SCAN is not a valid laser_scan_t");
        continue;
      }
      Event e;
      e.kind = Event::Kind::kScan;
      e.utime = msg.utime;
      try {
        e.scan = from_message(msg);
      } catch (const std::invalid_argument& err) {
        d.report.skip(path, index, err.what());
        continue;
      }
      d.events.push_back(std::move(e));
    } else if (ev->channel == channels::kWheelOdometry) {
      wheel_odometry_t msg{};
      if (!decode_exact(ev->data, ev->datalen, msg)) {
        d.report.skip(path, index, "event on WHEEL_ODOMETRY is not a valid wheel_odometry_t");
        continue;
      }
      Event e;
      e.kind = Event::Kind::kOdometry;
      e.utime = msg.utime;
      e.odometry = reading_of(from_message(msg));
      d.events.push_back(e);
    } else {
      ++d.report.ignored;  // other channels of a recorded run
    }
  }
  if (index == 0) throw ReadError(path + ": an empty or damaged LCM log (no event could be read)");
  return d;
}

}  // namespace slamnav::eval
