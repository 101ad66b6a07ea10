#include "dataset.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav::eval {

OdometryReading reading_of(const WheelOdometry& odometry) {
  return {odometry.pose, odometry.v, odometry.omega, odometry.left_distance,
          odometry.right_distance};
}

WheelOdometry wheel_odometry_of(int64_t utime, const OdometryReading& reading) {
  WheelOdometry odometry;
  odometry.utime = utime;
  odometry.left_distance = reading.left_distance;
  odometry.right_distance = reading.right_distance;
  odometry.pose = reading.pose;
  odometry.v = reading.v;
  odometry.omega = reading.omega;
  return odometry;
}

void ReadReport::skip(const std::string& file, size_t line, const std::string& reason) {
  ++skipped;
  if (problems.size() < kMaxProblems)
    problems.push_back(file + ":" + std::to_string(line) + ": " + reason);
}

void Dataset::add_odometry_and_scan(int64_t utime, const OdometryReading& odometry,
                                    LaserScan scan) {
  Event o;
  o.kind = Event::Kind::kOdometry;
  o.utime = utime;
  o.odometry = odometry;
  events.push_back(o);
  Event s;
  s.kind = Event::Kind::kScan;
  s.utime = utime;
  scan.utime = utime;
  s.scan = std::move(scan);
  events.push_back(std::move(s));
}

size_t Dataset::scan_count() const {
  size_t n = 0;
  for (const auto& e : events) n += e.kind == Event::Kind::kScan;
  return n;
}

size_t Dataset::non_increasing_scan_steps() const {
  size_t count = 0;
  int64_t last = 0;
  bool first = true;
  for (const auto& e : events) {
    if (e.kind != Event::Kind::kScan) continue;
    if (!first && e.utime <= last) ++count;
    last = e.utime;
    first = false;
  }
  return count;
}

double Dataset::duration_s() const {
  if (events.empty()) return 0.0;
  return to_seconds(events.back().utime - events.front().utime);
}

}  // namespace slamnav::eval
