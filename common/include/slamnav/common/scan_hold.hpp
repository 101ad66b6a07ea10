#pragma once
// A scan waits for the odometry of its time. Odometry and scans come on their own channels,
// and a relay (slamnav-odometry's fusion) puts the odometry of a scan's time after the scan on
// the wire, by more of the log's time the faster it is replayed. A scan is handed on once
// odometry stamped at or after it came (its prior is then interpolated, never extrapolated
// from what happened to have arrived), or when the next scan comes first (the odometry
// stalls: it goes on with what there is), or before any odometry at all (a robot with none).
// Every consumer that takes both, live and offline, holds scans the same way, so a log
// replayed at any speed gives the offline result. Time from the stamps only.
#include <cstdint>
#include <optional>
#include <vector>

#include "slamnav/common/laser_scan.hpp"

namespace slamnav {

class ScanHold {
 public:
  // The scans to handle now, in order (the held one first, when this one displaces it).
  std::vector<LaserScan> on_scan(LaserScan scan);
  // Odometry stamped `utime` was taken: the held scan, if this covers it.
  std::optional<LaserScan> on_odometry(int64_t utime);
  // The held scan, at the end of a log or at shutdown.
  std::optional<LaserScan> flush();

 private:
  std::optional<LaserScan> held_;
  std::optional<int64_t> latest_odometry_;
};

}  // namespace slamnav
