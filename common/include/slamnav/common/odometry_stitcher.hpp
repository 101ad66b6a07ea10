#pragma once
// A base driver started again (a crash, a restart by its supervisor) starts its odometry at
// zero. The consumers (mapper, landmark SLAM, controller) would take the jump back for motion;
// stitched onto where the last reading left off, the stream stays one odometry frame. The
// robot stands while its driver is down (the motor controller's watchdog stops it), so the
// stitch is off only by what it rolled meanwhile, which the scan matching takes up.
#include <cstdint>

#include "slamnav/common/diff_drive.hpp"

namespace slamnav {

class OdometryStitcher {
 public:
  // The reading in the first driver's frame; a restart is a reading after a silence of at
  // least kRestartSilenceUs that is at the origin with both wheel distances at zero, where the
  // last one was not. A reading older than the last (a log replayed again) starts over.
  WheelOdometry continued(const WheelOdometry& reading);
  int restarts() const { return restarts_; }
  // Where the continued frame has the current driver's origin: a map saved against the
  // continued frame is saved against the driver's with it, for a consumer started again
  // (whose stitcher starts with the driver's frame).
  const Pose2& odometry_from_driver() const { return offset_; }

  static constexpr int64_t kRestartSilenceUs = 500'000;

 private:
  bool restarted(const WheelOdometry& reading) const;

  bool seen_ = false;
  WheelOdometry last_raw_, last_out_;
  Pose2 offset_;  // the first frame's pose of the current driver's origin
  double left_offset_ = 0.0, right_offset_ = 0.0;
  int restarts_ = 0;
};

}  // namespace slamnav
