#pragma once
// A recorded run as the offline tools see it, whatever file it came from: a time-ordered
// stream of odometry, scans and landmark observations, plus a reference trajectory when the
// log has one. Times are the log's own, in microseconds.
#include <cstdint>
#include <string>
#include <vector>

#include "slamnav/common/diff_drive.hpp"
#include "slamnav/common/laser_scan.hpp"
#include "slamnav/common/pose2.hpp"

namespace slamnav::eval {

struct StampedPose {
  int64_t utime = 0;
  Pose2 pose;
};
using Trajectory = std::vector<StampedPose>;

struct OdometryReading {
  Pose2 pose;                  // dead-reckoned pose in the odometry frame
  double v = 0.0;              // m/s (0 when the log has none)
  double omega = 0.0;          // rad/s
  double left_distance = 0.0;  // cumulative wheel travel (m), when the log has encoders
  double right_distance = 0.0;
};

// Between a log's reading and the base's odometry (wheel_odometry_t): wheel speeds are not kept.
OdometryReading reading_of(const WheelOdometry& odometry);
WheelOdometry wheel_odometry_of(int64_t utime, const OdometryReading& reading);

struct LandmarkObservation {
  int id = -1;           // the log's landmark id (barcode subject), -1 when unknown
  double range = 0.0;    // m
  double bearing = 0.0;  // rad, counter-clockwise in the robot frame
};

struct Event {
  enum class Kind { kOdometry, kScan, kLandmarks };
  Kind kind = Kind::kOdometry;
  int64_t utime = 0;
  OdometryReading odometry;                    // kOdometry
  LaserScan scan;                              // kScan
  std::vector<LandmarkObservation> landmarks;  // kLandmarks
};

struct LandmarkTruth {
  int id = 0;
  double x = 0.0;
  double y = 0.0;
};

// What a reader met on its way: it never stops for a bad line, it reports it.
struct ReadReport {
  size_t lines = 0;                   // lines read (including comments and metadata)
  size_t skipped = 0;                 // bad lines skipped
  size_t ignored = 0;                 // well-formed lines of kinds the reader does not use
  std::vector<std::string> problems;  // "file:line: reason", the first kMaxProblems
  std::vector<std::string> warnings;  // about the log as a whole (e.g. unusable timestamps)
  static constexpr size_t kMaxProblems = 50;

  void skip(const std::string& file, size_t line, const std::string& reason);
};

struct Dataset {
  std::string source;         // the path it was read from
  std::string format;         // "carmen", "slambot", "breezyslam", "mrclam", "rplidar-c1", "lcm"
  std::vector<Event> events;  // in the log's order (merged by time for multi-file logs)
  Trajectory reference;       // ground truth or a corrected trajectory; may be empty
  std::vector<LandmarkTruth> landmark_truth;
  ReadReport report;

  // Appends an odometry reading and the scan taken with it, both at `utime`.
  void add_odometry_and_scan(int64_t utime, const OdometryReading& odometry, LaserScan scan);
  size_t scan_count() const;
  // How many scans are not later than the scan before them. A few (Intel has 4 of 910)
  // only blur time-based matching there; many mean the log's clock is broken.
  size_t non_increasing_scan_steps() const;
  // More than 1 % of the steps go back or stand still: match poses by order, not time.
  bool clock_broken() const { return non_increasing_scan_steps() * 100 > scan_count(); }
  double duration_s() const;
};

}  // namespace slamnav::eval
