// UTIAS MRCLAM (Leung et al., IJRR 2011). Files per robot: RobotN_Odometry.dat (t v omega),
// RobotN_Measurement.dat (t barcode range bearing), RobotN_Groundtruth.dat (t x y theta);
// shared: Landmark_Groundtruth.dat (subject x y sx sy) and Barcodes.dat (subject barcode).
// Subjects 1-5 are the robots: measurements of their barcodes are not landmarks.
#include <cmath>
#include <filesystem>
#include <map>

#include "readers.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav::eval {
namespace {

constexpr int kRobotSubjects = 5;

// "dir/Robot3_Odometry.dat.gz" -> "dir/Robot3_<part>.dat[.gz]" (whichever exists).
std::string sibling(const std::string& odometry_path, const std::string& from,
                    const std::string& to) {
  std::string base = odometry_path;
  const auto at = base.rfind(from);
  if (at == std::string::npos) return "";
  base.replace(at, from.size(), to);
  for (const std::string& candidate : {base, base + ".gz", base.substr(0, base.size() - 3)}) {
    if (std::filesystem::exists(candidate)) return candidate;
  }
  return base;
}

std::string shared_file(const std::string& odometry_path, const std::string& name) {
  const auto dir = std::filesystem::path(odometry_path).parent_path();
  for (const std::string& candidate : {name, name + ".gz"}) {
    if (std::filesystem::exists(dir / candidate)) return (dir / candidate).string();
  }
  return (dir / name).string();
}

template <class Row>
void read_table(Dataset& d, const std::string& path, size_t columns, Row row) {
  read_number_rows(path, columns, d.report, row);
}

int64_t us(double seconds) {
  return to_microseconds(seconds);
}

// Dead reckoning from the (v, omega) samples: each holds until the next one.
void read_odometry(Dataset& d, const std::string& path) {
  Pose2 pose;
  double v_prev = 0.0, w_prev = 0.0;
  int64_t t_prev = -1;
  read_table(d, path, 3, [&](const std::vector<double>& v) {
    const int64_t t = us(v[0]);
    if (t_prev >= 0) {
      const double dt = to_seconds(t - t_prev);
      const double mid = pose.theta + w_prev * dt / 2.0;
      pose = {pose.x + v_prev * dt * std::cos(mid), pose.y + v_prev * dt * std::sin(mid),
              wrap_angle(pose.theta + w_prev * dt)};
    }
    Event e;
    e.kind = Event::Kind::kOdometry;
    e.utime = t;
    e.odometry.pose = pose;
    e.odometry.v = v[1];
    e.odometry.omega = v[2];
    d.events.push_back(e);
    t_prev = t;
    v_prev = v[1];
    w_prev = v[2];
  });
  if (d.events.empty()) throw ReadError(path + ": no odometry sample in this MRCLAM file");
}

// Range-bearing sightings of the landmarks (not of the other robots), one event per time.
void read_measurements(Dataset& d, const std::string& path,
                       const std::map<int, int>& subject_of_barcode) {
  read_table(d, path, 4, [&](const std::vector<double>& v) {
    const auto it = subject_of_barcode.find(static_cast<int>(v[1]));
    if (it == subject_of_barcode.end() || it->second <= kRobotSubjects) {
      ++d.report.ignored;  // another robot, or an unknown barcode
      return;
    }
    const int64_t t = us(v[0]);
    if (d.events.empty() || d.events.back().kind != Event::Kind::kLandmarks ||
        d.events.back().utime != t) {
      Event e;
      e.kind = Event::Kind::kLandmarks;
      e.utime = t;
      d.events.push_back(e);
    }
    d.events.back().landmarks.push_back({it->second, v[2], v[3]});
  });
}

}  // namespace

Dataset read_mrclam(const std::string& path) {
  if (path.find("_Odometry.dat") == std::string::npos) {
    throw ReadError(path + ": give the RobotN_Odometry.dat file of an MRCLAM dataset");
  }
  Dataset d;
  d.source = path;
  d.format = "mrclam";
  std::map<int, int> subject_of_barcode;
  read_table(d, shared_file(path, "Barcodes.dat"), 2, [&](const std::vector<double>& v) {
    subject_of_barcode[static_cast<int>(v[1])] = static_cast<int>(v[0]);
  });
  read_table(d, shared_file(path, "Landmark_Groundtruth.dat"), 5,
             [&](const std::vector<double>& v) {
               d.landmark_truth.push_back({static_cast<int>(v[0]), v[1], v[2]});
             });
  read_table(d, sibling(path, "_Odometry", "_Groundtruth"), 4, [&](const std::vector<double>& v) {
    d.reference.push_back({us(v[0]), {v[1], v[2], v[3]}});
  });
  read_odometry(d, path);
  read_measurements(d, sibling(path, "_Odometry", "_Measurement"), subject_of_barcode);
  return d;
}

}  // namespace slamnav::eval
