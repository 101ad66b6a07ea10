#pragma once
// Recent odometry poses by time, for the pose at a scan's time (interpolated between the
// readings around it). Readings arrive at 50 Hz, scans at 10 Hz and later than their start.
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

#include "slamnav/common/pose2.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav {

class OdometryBuffer {
 public:
  explicit OdometryBuffer(double keep_s = 5.0) : keep_us_(to_microseconds(keep_s)) {}
  // A reading older than the newest means the source restarted (a log replayed again): start
  // over. One stamped as the newest replaces it.
  void push(int64_t utime, const Pose2& pose);
  // Interpolated at `utime`; the nearest end outside the buffer; nullopt when empty.
  std::optional<Pose2> at(int64_t utime) const;
  bool empty() const { return readings_.empty(); }
  // The newest reading (time, pose); nullopt when empty.
  std::optional<std::pair<int64_t, Pose2>> newest() const {
    if (readings_.empty()) return std::nullopt;
    return readings_.back();
  }

 private:
  int64_t keep_us_;
  std::deque<std::pair<int64_t, Pose2>> readings_;
};

}  // namespace slamnav
