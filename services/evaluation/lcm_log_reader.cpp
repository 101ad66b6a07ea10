// LCM logs written by lcm-logger or `slamnav-log convert`: laser_scan_t on LIDAR_SCAN and
// wheel_odometry_t on WHEEL_ODOMETRY, in the order and with the times they were recorded.
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include "readers.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/common/lcm_convert.hpp"
#include "slamnav/common/lcm_log.hpp"
#include "slamnav/laser_scan_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"

namespace slamnav::eval {

Dataset read_lcm_log(const std::string& path) {
  std::optional<LcmLogReader> opened;
  try {
    opened.emplace(path);
  } catch (const std::runtime_error& e) {
    throw ReadError(e.what());
  }
  LcmLogReader& log = *opened;
  Dataset d;
  d.source = path;
  d.format = "lcm";
  size_t index = 0;
  for (const lcm::LogEvent* ev = log.next(); ev != nullptr; ev = log.next()) {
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
      if (!std::isfinite(msg.x) || !std::isfinite(msg.y) || !std::isfinite(msg.theta)) {
        d.report.skip(path, index, "event on WHEEL_ODOMETRY has a non-finite pose");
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
  if (log.damaged()) d.report.warnings.push_back(log.damage_note());
  return d;
}

}  // namespace slamnav::eval
