#include "slamnav/common/odometry_buffer.hpp"

#include <algorithm>
#include <iterator>

namespace slamnav {

void OdometryBuffer::push(int64_t utime, const Pose2& pose) {
  if (!readings_.empty() && utime < readings_.back().first) readings_.clear();
  // Stamped as the newest: it is the odometry now (a broken clock stamps every reading alike).
  if (!readings_.empty() && utime == readings_.back().first) {
    readings_.back().second = pose;
    return;
  }
  readings_.emplace_back(utime, pose);
  while (readings_.size() > 2 && readings_.front().first < utime - keep_us_) readings_.pop_front();
}

std::optional<Pose2> OdometryBuffer::at(int64_t utime) const {
  if (readings_.empty()) return std::nullopt;
  if (utime <= readings_.front().first) return readings_.front().second;
  if (utime >= readings_.back().first) return readings_.back().second;
  const auto after = std::lower_bound(readings_.begin(), readings_.end(), utime,
                                      [](const auto& e, int64_t t) { return e.first < t; });
  const auto before = std::prev(after);
  const double span = static_cast<double>(after->first - before->first);
  const double f = span > 0.0 ? static_cast<double>(utime - before->first) / span : 0.0;
  return interpolate(before->second, after->second, f);
}

}  // namespace slamnav
