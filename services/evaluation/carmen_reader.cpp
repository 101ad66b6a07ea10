// CARMEN log formats (as written by carmen's logger and by GMapping's tools):
//   FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp host logger_timestamp
//   RLASER  (the same, rear laser)
//   ROBOTLASER1 type start_angle fov resolution max_range accuracy remission_mode
//               n r1..rn m rem1..remm laser_x laser_y laser_theta robot_x robot_y robot_theta
//               tv rv forward_safety side_safety turn_axis ipc_timestamp host logger_timestamp
//   ODOM x y theta tv rv accel ipc_timestamp host logger_timestamp
//   TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta ipc_timestamp host logger_ts
//   PARAM name value [...]
// FLASER/RLASER carry no field of view: it comes from a *_laser_fov PARAM, else 180 degrees.
// n odd (181, 361) spans the field inclusively; n even (180, 360) puts the last beam one step
// short of its end, as carmen's own readers do.
#include <cmath>
#include <map>

#include "readers.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav::eval {
namespace {

struct CarmenState {
  double front_fov_deg = 180.0;
  double rear_fov_deg = 180.0;
  double front_offset = 0.0;  // laser x on the robot (m)
  double rear_offset = 0.0;
  double max_range = 0.0;  // 0 = unknown
};

double deg(double d) {
  return d * M_PI / 180.0;
}

bool parse_all(const std::vector<std::string>& f, size_t from, size_t count,
               std::vector<double>& out) {
  out.resize(count);
  for (size_t i = 0; i < count; ++i) {
    if (!parse_double(f[from + i], out[i])) return false;
  }
  return true;
}

// Fills a scan's ranges and angles; invalid (non-positive) ranges are kept out.
void fill_beams(LaserScan& scan, const std::vector<double>& ranges, double start, double step,
                double max_range) {
  for (size_t i = 0; i < ranges.size(); ++i) {
    const double r = ranges[i];
    if (!(r > 0.0) || (max_range > 0.0 && r >= max_range)) continue;
    scan.push_back(static_cast<float>(r),
                   static_cast<float>(wrap_angle(start + step * static_cast<double>(i))), 0);
  }
}

void add_scan_and_odometry(Dataset& d, int64_t utime, LaserScan scan, const Pose2& pose,
                           const Pose2& odom) {
  OdometryReading reading;
  reading.pose = odom;
  d.add_odometry_and_scan(utime, reading, std::move(scan));
  d.reference.push_back({utime, pose});
}

class CarmenParser {
 public:
  CarmenParser(Dataset& d, const std::string& path) : d_(d), path_(path) {}

  void line(const std::vector<std::string>& f, size_t n) {
    line_ = n;
    const std::string& kind = f[0];
    if (kind == "FLASER" || kind == "RLASER") return old_laser(f, kind == "RLASER");
    if (kind == "ROBOTLASER1" || kind == "ROBOTLASER2") return robot_laser(f);
    if (kind == "ODOM") return odom(f);
    if (kind == "TRUEPOS") return truepos(f);
    if (kind == "PARAM") return param(f);
    ++d_.report.ignored;  // RAWLASER*, NEFF, SYNC, GPS...: not used here
  }
  size_t recognised() const { return recognised_; }

 private:
  void bad(const std::string& why) { d_.report.skip(path_, line_, why); }

  bool timestamp(const std::vector<std::string>& f, size_t at, int64_t& utime) {
    double t = 0.0;
    if (at >= f.size() || !parse_double(f[at], t)) return false;
    utime = to_microseconds(t);
    return true;
  }

  void old_laser(const std::vector<std::string>& f, bool rear) {
    long n = 0;
    if (f.size() < 2 || !parse_int(f[1], n) || n <= 0 || n > 100000)
      return bad("beam count is not a positive integer");
    const size_t expected = 2 + static_cast<size_t>(n) + 6 + 3;
    if (f.size() != expected) {
      return bad("expected " + std::to_string(expected) + " fields for " + std::to_string(n) +
                 " beams, got " + std::to_string(f.size()));
    }
    std::vector<double> ranges, poses;
    if (!parse_all(f, 2, static_cast<size_t>(n), ranges))
      return bad("a range is not a finite number");
    if (!parse_all(f, 2 + static_cast<size_t>(n), 6, poses))
      return bad("a pose value is not a finite number");
    int64_t utime = 0;
    if (!timestamp(f, 2 + static_cast<size_t>(n) + 6, utime))
      return bad("ipc_timestamp is not a number");
    ++recognised_;
    const double fov = deg(rear ? state_.rear_fov_deg : state_.front_fov_deg);
    const double step = fov / static_cast<double>(n % 2 == 1 ? n - 1 : n);
    LaserScan scan;
    scan.sensor = rear ? "carmen_rear_laser" : "carmen_front_laser";
    scan.range_max = static_cast<float>(state_.max_range);
    scan.sensor_pose = rear ? Pose2(state_.rear_offset, 0, M_PI) : Pose2(state_.front_offset, 0, 0);
    fill_beams(scan, ranges, -fov / 2.0, step, state_.max_range);
    add_scan_and_odometry(d_, utime, std::move(scan), {poses[0], poses[1], poses[2]},
                          {poses[3], poses[4], poses[5]});
  }

  void robot_laser(const std::vector<std::string>& f) {
    // type start fov res max_range accuracy remission_mode n ...
    std::vector<double> head;
    if (f.size() < 9 || !parse_all(f, 1, 7, head)) return bad("ROBOTLASER1 header is not numeric");
    long n = 0;
    if (!parse_int(f[8], n) || n <= 0 || n > 100000)
      return bad("beam count is not a positive integer");
    const size_t rem_at = 9 + static_cast<size_t>(n);
    long m = 0;
    if (f.size() <= rem_at || !parse_int(f[rem_at], m) || m < 0)
      return bad("remission count missing or bad");
    const size_t tail = rem_at + 1 + static_cast<size_t>(m);
    const size_t expected = tail + 11 + 3;
    if (f.size() != expected) {
      return bad("expected " + std::to_string(expected) + " fields, got " +
                 std::to_string(f.size()));
    }
    std::vector<double> ranges, poses;
    if (!parse_all(f, 9, static_cast<size_t>(n), ranges))
      return bad("a range is not a finite number");
    if (!parse_all(f, tail, 11, poses)) return bad("a pose value is not a finite number");
    int64_t utime = 0;
    if (!timestamp(f, tail + 11, utime)) return bad("ipc_timestamp is not a number");
    ++recognised_;
    const Pose2 laser(poses[0], poses[1], poses[2]);
    const Pose2 robot(poses[3], poses[4], poses[5]);
    LaserScan scan;
    scan.sensor = "carmen_robotlaser";
    // head: type, start_angle, fov, resolution, max_range, accuracy, remission_mode
    scan.range_max = static_cast<float>(head[4]);
    scan.sensor_pose = between(robot, laser);
    fill_beams(scan, ranges, head[1], head[3], head[4]);
    add_scan_and_odometry(d_, utime, std::move(scan), robot, robot);
  }

  void odom(const std::vector<std::string>& f) {
    std::vector<double> v;
    if (f.size() != 10 || !parse_all(f, 1, 6, v))
      return bad("ODOM needs x y theta tv rv accel timestamp host logger_ts");
    int64_t utime = 0;
    if (!timestamp(f, 7, utime)) return bad("ipc_timestamp is not a number");
    ++recognised_;
    // High-rate odometry is counted but not fed: each laser line carries its own odometry
    // pose at the scan's time, and two odometry streams could disagree.
    ++d_.report.ignored;
  }

  void truepos(const std::vector<std::string>& f) {
    std::vector<double> v;
    if (f.size() != 10 || !parse_all(f, 1, 6, v))
      return bad("TRUEPOS needs 6 pose values, timestamp, host, logger_ts");
    int64_t utime = 0;
    if (!timestamp(f, 7, utime)) return bad("ipc_timestamp is not a number");
    ++recognised_;
    truth_.push_back({utime, {v[0], v[1], v[2]}});
  }

  void param(const std::vector<std::string>& f) {
    if (f.size() < 3) return bad("PARAM needs a name and a value");
    ++recognised_;
    const std::string& name = f[1];
    double value = 0.0;
    if (!parse_double(f[2], value)) return;  // "on", "off", file names...
    auto ends_with = [&](const std::string& s) {
      return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
    };
    if (ends_with("front_laser_fov") || name == "laser_laser1_fov") state_.front_fov_deg = value;
    if (ends_with("rear_laser_fov") || name == "laser_laser2_fov") state_.rear_fov_deg = value;
    if (name == "robot_frontlaser_offset") state_.front_offset = value;
    if (name == "robot_rearlaser_offset") state_.rear_offset = value;
    if (name == "robot_front_laser_max" && value > 0.0) state_.max_range = value;
  }

 public:
  Trajectory truth_;

 private:
  Dataset& d_;
  std::string path_;
  size_t line_ = 0;
  size_t recognised_ = 0;
  CarmenState state_;
};

}  // namespace

Dataset read_carmen(const std::string& path) {
  Dataset d;
  d.source = path;
  d.format = "carmen";
  LineReader in(path);
  CarmenParser parser(d, path);
  std::string line;
  while (in.next(line)) {
    ++d.report.lines;
    const auto f = split_fields(line);
    if (f.empty() || f[0][0] == '#') continue;
    parser.line(f, in.line_number());
  }
  if (parser.recognised() == 0) {
    throw ReadError(path +
                    ": not a CARMEN log (no FLASER, RLASER, ROBOTLASER1, ODOM or PARAM line in " +
                    std::to_string(d.report.lines) + " lines)");
  }
  // TRUEPOS, where present, is the ground truth; else the laser lines' pose (a corrected log).
  if (!parser.truth_.empty()) d.reference = parser.truth_;
  return d;
}

}  // namespace slamnav::eval
