// Logs of robots with wheel encoders and a LIDAR, one line per scan:
//  - SLAMbot (Dagu Rover 5 + RPLIDAR A1): left_ticks right_ticks t_ms, 360 ranges in mm, one
//    per degree (clockwise, as the RPLIDAR measures), 0 = no return, valid 100-6000 mm.
//    1000/3 ticks per wheel turn, 58.2 mm wheels, 190 mm tread separation.
//  - BreezySLAM (Hokuyo URG-04LX): t_us, a field, left_ticks right_ticks, 20 more fields,
//    then 682 ranges in mm over 240 degrees counter-clockwise, max 4000 mm (BreezySLAM's own
//    reader drops the line's last field, so 683 values follow and the last is not a range).
//    2000 ticks per wheel turn, 77 mm wheel radius, 165 mm half axle.
// Odometry is dead-reckoned from the ticks with the authors' robot constants.
#include <cmath>

#include "readers.hpp"

namespace slamnav::eval {
namespace {

struct WheelRobot {
  double ticks_per_turn;
  double wheel_circumference;  // m
  double wheelbase;            // m
};

// Integrates encoder ticks into odometry events (midpoint heading, as the base service does).
class TickOdometry {
 public:
  explicit TickOdometry(WheelRobot robot) : robot_(robot) {}
  OdometryReading update(long left_ticks, long right_ticks) {
    if (!started_) {
      left0_ = left_ticks;
      right0_ = right_ticks;
      started_ = true;
    }
    const double left = (left_ticks - left0_) / robot_.ticks_per_turn * robot_.wheel_circumference;
    const double right = (right_ticks - right0_) / robot_.ticks_per_turn * robot_.wheel_circumference;
    const double dl = left - reading_.left_distance;
    const double dr = right - reading_.right_distance;
    const double dtheta = (dr - dl) / robot_.wheelbase;
    const double mid = reading_.pose.theta + dtheta / 2.0;
    reading_.pose = {reading_.pose.x + (dl + dr) / 2.0 * std::cos(mid), reading_.pose.y + (dl + dr) / 2.0 * std::sin(mid),
                     wrap_angle(reading_.pose.theta + dtheta)};
    reading_.left_distance = left;
    reading_.right_distance = right;
    return reading_;
  }

 private:
  WheelRobot robot_;
  bool started_ = false;
  long left0_ = 0;
  long right0_ = 0;
  OdometryReading reading_;
};

// Ranges in integer millimetres at fields [first, first + count); those within
// [min_mm, max_mm] join the scan at angle(i). False when a field is not a non-negative integer.
template <class Angle>
bool parse_mm_ranges(const std::vector<std::string>& f, size_t first, size_t count, long min_mm, long max_mm,
                     Angle angle, LaserScan& scan) {
  for (size_t i = 0; i < count; ++i) {
    long mm = 0;
    if (!parse_int(f[first + i], mm) || mm < 0) return false;
    if (mm >= min_mm && mm <= max_mm) scan.push_back(static_cast<float>(mm) * 1e-3f, static_cast<float>(angle(i)), 0);
  }
  return true;
}

void require_some(const Dataset& d, const std::string& path, const char* what) {
  if (d.scan_count() == 0) {
    throw ReadError(path + ": not a " + std::string(what) + " log (no valid line in " +
                    std::to_string(d.report.lines) + " lines; first problem: " +
                    (d.report.problems.empty() ? "none" : d.report.problems.front()) + ")");
  }
}

}  // namespace

Dataset read_slambot(const std::string& path) {
  constexpr size_t kFields = 3 + 360;
  Dataset d;
  d.source = path;
  d.format = "slambot";
  TickOdometry odometry({1000.0 / 3.0, M_PI * 0.0582, 0.190});
  LineReader in(path);
  std::string line;
  while (in.next(line)) {
    ++d.report.lines;
    const auto f = split_fields(line);
    if (f.empty()) continue;
    if (f.size() != kFields) {
      d.report.skip(path, in.line_number(), "expected 363 fields (ticks, ticks, t_ms, 360 ranges), got " +
                                               std::to_string(f.size()) + (f.size() < kFields ? " (cut off?)" : ""));
      continue;
    }
    long left = 0, right = 0, t_ms = 0;
    if (!parse_int(f[0], left) || !parse_int(f[1], right) || !parse_int(f[2], t_ms)) {
      d.report.skip(path, in.line_number(), "ticks and time must be integers");
      continue;
    }
    LaserScan scan;
    scan.sensor = "rplidar_a1";
    scan.range_min = 0.1f;
    scan.range_max = 6.0f;
    // One range per degree, clockwise as the RPLIDAR measures.
    const auto angle = [](size_t deg) { return wrap_angle(-static_cast<double>(deg) * M_PI / 180.0); };
    if (!parse_mm_ranges(f, 3, 360, 100, 6000, angle, scan)) {
      d.report.skip(path, in.line_number(), "a range is not a non-negative integer (mm)");
      continue;
    }
    d.add_odometry_and_scan(t_ms * 1000, odometry.update(left, right), std::move(scan));
  }
  require_some(d, path, "SLAMbot");
  return d;
}

Dataset read_breezyslam(const std::string& path) {
  constexpr size_t kRanges = 682;
  constexpr size_t kFirstRange = 24;
  Dataset d;
  d.source = path;
  d.format = "breezyslam";
  TickOdometry odometry({2000.0, 2.0 * M_PI * 0.077, 2.0 * 0.165});
  LineReader in(path);
  std::string line;
  while (in.next(line)) {
    ++d.report.lines;
    const auto f = split_fields(line);
    if (f.empty()) continue;
    if (f.size() < kFirstRange + kRanges) {
      d.report.skip(path, in.line_number(), "expected at least " + std::to_string(kFirstRange + kRanges) +
                                               " fields, got " + std::to_string(f.size()));
      continue;
    }
    long t_us = 0, left = 0, right = 0;
    if (!parse_int(f[0], t_us) || !parse_int(f[2], left) || !parse_int(f[3], right)) {
      d.report.skip(path, in.line_number(), "time and ticks must be integers");
      continue;
    }
    LaserScan scan;
    scan.sensor = "hokuyo_urg04lx";
    scan.range_min = 0.02f;
    scan.range_max = 4.0f;
    const double fov = 240.0 * M_PI / 180.0;
    const auto angle = [&](size_t i) { return -fov / 2 + fov * static_cast<double>(i) / (kRanges - 1); };
    if (!parse_mm_ranges(f, kFirstRange, kRanges, 20, 4000, angle, scan)) {
      d.report.skip(path, in.line_number(), "a range is not a non-negative integer (mm)");
      continue;
    }
    d.add_odometry_and_scan(t_us, odometry.update(left, right), std::move(scan));
  }
  require_some(d, path, "BreezySLAM");
  return d;
}

}  // namespace slamnav::eval
