#include "slamnav/common/scan_hold.hpp"

#include <algorithm>

namespace slamnav {

std::vector<LaserScan> ScanHold::on_scan(LaserScan scan) {
  std::vector<LaserScan> ready;
  if (held_) ready.push_back(std::move(*flush()));
  if (!latest_odometry_ || *latest_odometry_ >= scan.utime)
    ready.push_back(std::move(scan));
  else
    held_ = std::move(scan);
  return ready;
}

std::optional<LaserScan> ScanHold::on_odometry(int64_t utime) {
  latest_odometry_ = latest_odometry_ ? std::max(*latest_odometry_, utime) : utime;
  if (held_ && *latest_odometry_ >= held_->utime) return flush();
  return std::nullopt;
}

std::optional<LaserScan> ScanHold::flush() {
  std::optional<LaserScan> out = std::move(held_);
  held_.reset();
  return out;
}

}  // namespace slamnav
