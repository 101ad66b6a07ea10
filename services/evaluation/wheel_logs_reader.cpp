// Logs of robots with wheel encoders and a LIDAR, one line per scan:
//  - SLAMbot (Dagu Rover 5 + RPLIDAR A1): left_ticks right_ticks t_ms, 360 ranges in mm, one
//    per degree (clockwise, as the RPLIDAR measures), 0 = no return, valid 100-6000 mm.
//    1000/3 ticks per wheel turn, 58.2 mm wheels (turns: see kSlambotTurnTrack). Its
//    microcontroller sends 16-bit counters that wrap: ticks as signed, the millisecond clock as
//    unsigned.
//  - BreezySLAM (Hokuyo URG-04LX): t_us, a field, left_ticks right_ticks, 20 more fields,
//    then 682 ranges in mm over 240 degrees counter-clockwise, max 4000 mm (BreezySLAM's own
//    reader drops the line's last field, so 683 values follow and the last is not a range).
//    2000 ticks per wheel turn, 77 mm wheel radius, 165 mm half axle. The rig as the authors
//    describe it (their MinesURG04LX): the laser 145 mm ahead of the axle, and the 70 beams
//    at each end of the scan (plus the one next to them) not used.
// Odometry is dead-reckoned from the ticks with the authors' robot constants.
#include <cmath>
#include <cstdlib>

#include "readers.hpp"
#include "slamnav/common/diff_drive.hpp"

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
    const double right =
        (right_ticks - right0_) / robot_.ticks_per_turn * robot_.wheel_circumference;
    reading_.pose = drive_wheels(reading_.pose, left - reading_.left_distance,
                                 right - reading_.right_distance, robot_.wheelbase);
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

// The shortest way from a to b round a 16-bit counter's circle.
long step16(long a, long b) {
  return ((b - a) % 65536 + 65536 + 32768) % 65536 - 32768;
}

// A 16-bit counter that wraps around, made continuous: each step is taken the short way round
// the circle, or, for a clock, always forward.
class Unwrapped16 {
 public:
  explicit Unwrapped16(bool forward_only) : forward_only_(forward_only) {}
  long next(long raw) {
    if (started_) {
      const long step = step16(last_raw_, raw);
      value_ += forward_only_ && step < 0 ? step + 65536 : step;
    } else {
      value_ = raw;
      started_ = true;
    }
    last_raw_ = raw;
    return value_;
  }

 private:
  bool forward_only_;
  bool started_ = false;
  long last_raw_ = 0;
  long value_ = 0;
};

// A scan's ranges in integer millimetres, beam i at field first + i.
struct MmRanges {
  size_t first = 0;      // field of beam 0
  size_t count = 0;      // beams in the line
  size_t used_from = 0;  // beams [used_from, used_to) join the scan ...
  size_t used_to = 0;
  long min_mm = 0;  // ... when within [min_mm, max_mm]
  long max_mm = 0;
};

// Beam i joins the scan at angle(i). False when a field is not a non-negative integer.
template <class Angle>
bool parse_mm_ranges(const std::vector<std::string>& f, const MmRanges& layout, Angle angle,
                     LaserScan& scan) {
  for (size_t i = 0; i < layout.count; ++i) {
    long mm = 0;
    if (!parse_int(f[layout.first + i], mm) || mm < 0) return false;
    const bool used =
        i >= layout.used_from && i < layout.used_to && mm >= layout.min_mm && mm <= layout.max_mm;
    if (used) scan.push_back(static_cast<float>(mm) * 1e-3f, static_cast<float>(angle(i)), 0);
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

// The SLAMbot as its authors' base station configures it (breezySLAM_XBee.py): tracks 185 mm
// apart whose turns the encoders over-count by their empirical ANGULAR_FLUX of 1.62 (track
// slip), and the laser 35 mm behind the centre of rotation.
constexpr double kSlambotTurnTrack =
    0.185 * 1.62;                              // m, the wheelbase that turns come out right with
constexpr double kSlambotLaserAhead = -0.035;  // m

// One SLAMbot line as recorded: raw 16-bit counters and the scan.
struct SlambotRecord {
  size_t line = 0;
  long left = 0, right = 0, t_ms = 0;
  LaserScan scan;
};

// Counters too far apart for two consecutive lines: over 1000 ticks (0.55 m) or 10 s.
bool far_apart(const SlambotRecord& a, const SlambotRecord& b) {
  return std::abs(step16(a.left, b.left)) > 1000 || std::abs(step16(a.right, b.right)) > 1000 ||
         std::abs(step16(a.t_ms, b.t_ms)) > 10'000;
}

// The logs hold single corrupt lines whose counters jump away and straight back (four in the
// 30 m log): a line far from both neighbours while they are close to each other is skipped.
std::vector<SlambotRecord> without_glitches(std::vector<SlambotRecord> records, Dataset& d) {
  std::vector<SlambotRecord> kept;
  for (size_t i = 0; i < records.size(); ++i) {
    const bool glitch =
        !kept.empty() && i + 1 < records.size() && far_apart(kept.back(), records[i]) &&
        far_apart(records[i], records[i + 1]) && !far_apart(kept.back(), records[i + 1]);
    if (glitch) {
      d.report.skip(d.source, records[i].line,
                    "a corrupt record: ticks or time jump away from both neighbouring lines");
      continue;
    }
    kept.push_back(std::move(records[i]));
  }
  return kept;
}

std::vector<SlambotRecord> read_slambot_records(const std::string& path, Dataset& d) {
  constexpr size_t kFields = 3 + 360;
  std::vector<SlambotRecord> records;
  LineReader in(path);
  std::string line;
  while (in.next(line)) {
    ++d.report.lines;
    const auto f = split_fields(line);
    if (f.empty()) continue;
    if (f.size() != kFields) {
      d.report.skip(path, in.line_number(),
                    "expected 363 fields (ticks, ticks, t_ms, 360 ranges), got " +
                        std::to_string(f.size()) + (f.size() < kFields ? " (cut off?)" : ""));
      continue;
    }
    SlambotRecord r;
    r.line = in.line_number();
    if (!parse_int(f[0], r.left) || !parse_int(f[1], r.right) || !parse_int(f[2], r.t_ms)) {
      d.report.skip(path, in.line_number(), "ticks and time must be integers");
      continue;
    }
    r.scan.sensor = "rplidar_a1";
    r.scan.range_min = 0.1f;
    r.scan.range_max = 6.0f;
    r.scan.sensor_pose = Pose2(kSlambotLaserAhead, 0.0, 0.0);
    // One range per degree, clockwise as the RPLIDAR measures.
    const auto angle = [](size_t deg) {
      return wrap_angle(-static_cast<double>(deg) * M_PI / 180.0);
    };
    if (!parse_mm_ranges(f, {3, 360, 0, 360, 100, 6000}, angle, r.scan)) {
      d.report.skip(path, in.line_number(), "a range is not a non-negative integer (mm)");
      continue;
    }
    records.push_back(std::move(r));
  }
  return records;
}

}  // namespace

Dataset read_slambot(const std::string& path) {
  Dataset d;
  d.source = path;
  d.format = "slambot";
  TickOdometry odometry({1000.0 / 3.0, M_PI * 0.0582, kSlambotTurnTrack});
  Unwrapped16 left_ticks(false), right_ticks(false), clock_ms(true);
  for (auto& r : without_glitches(read_slambot_records(path, d), d)) {
    const OdometryReading reading =
        odometry.update(left_ticks.next(r.left), right_ticks.next(r.right));
    d.add_odometry_and_scan(clock_ms.next(r.t_ms) * 1000, reading, std::move(r.scan));
  }
  require_some(d, path, "SLAMbot");
  return d;
}

Dataset read_breezyslam(const std::string& path) {
  constexpr size_t kRanges = 682;
  constexpr size_t kFirstRange = 24;
  constexpr size_t kDetectionMargin = 70;
  constexpr double kLaserAhead = 0.145;  // m
  // 10 revolutions a second, 1024 steps a revolution, 682 of them measured.
  constexpr float kScanDuration = 0.1f * 682.0f / 1024.0f;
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
      d.report.skip(path, in.line_number(),
                    "expected at least " + std::to_string(kFirstRange + kRanges) + " fields, got " +
                        std::to_string(f.size()));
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
    scan.sensor_pose = Pose2(kLaserAhead, 0.0, 0.0);
    scan.scan_duration = kScanDuration;
    const double fov = 240.0 * M_PI / 180.0;
    const auto angle = [&](size_t i) {
      return -fov / 2 + fov * static_cast<double>(i) / (kRanges - 1);
    };
    const MmRanges layout{kFirstRange, kRanges, kDetectionMargin + 1, kRanges - kDetectionMargin,
                          20,          4000};
    if (!parse_mm_ranges(f, layout, angle, scan)) {
      d.report.skip(path, in.line_number(), "a range is not a non-negative integer (mm)");
      continue;
    }
    d.add_odometry_and_scan(t_us, odometry.update(left, right), std::move(scan));
  }
  require_some(d, path, "BreezySLAM");
  return d;
}

}  // namespace slamnav::eval
