#include <algorithm>
#include <cstdio>
#include <fstream>

#include "readers.hpp"

namespace slamnav::eval {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool is_lcm_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[4] = {0, 0, 0, 0};
  in.read(reinterpret_cast<char*>(magic), 4);
  return in && magic[0] == 0xED && magic[1] == 0xA1 && magic[2] == 0xDA && magic[3] == 0x01;
}

// Guesses a line-based format from the first line with data.
std::string sniff(const std::string& path) {
  LineReader in(path);
  std::string line;
  for (int n = 0; n < 200 && in.next(line); ++n) {
    const auto f = split_fields(line);
    if (f.empty() || f[0][0] == '#') continue;
    static const char* kCarmen[] = {"FLASER",  "RLASER", "ROBOTLASER1", "ODOM",     "PARAM",
                                    "TRUEPOS", "SYNC",   "NEFF",        "RAWLASER1"};
    for (const char* k : kCarmen) {
      if (f[0] == k) return "carmen";
    }
    if (f.size() == 363) return "slambot";
    if (f.size() >= 706) return "breezyslam";
    throw ReadError(path + ": not a log slamnav can read (first data line has " +
                    std::to_string(f.size()) + " fields and starts with '" + f[0].substr(0, 20) +
                    "'; formats: " + dataset_formats() + ")");
  }
  throw ReadError(path + ": no data line in the first 200 lines");
}

// Only logs assembled from several files need merging by time; a single-stream log keeps
// its own order, which is the truth even when its clock is broken.
void merge_by_time(Dataset& d) {
  std::stable_sort(d.events.begin(), d.events.end(),
                   [](const Event& a, const Event& b) { return a.utime < b.utime; });
  std::stable_sort(d.reference.begin(), d.reference.end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.utime < b.utime; });
}

void check_times(Dataset& d) {
  const size_t steps = d.non_increasing_scan_steps();
  if (steps == 0) return;
  d.report.warnings.push_back(
      d.source + ": " + std::to_string(steps) + " of " + std::to_string(d.scan_count()) +
      " scans are not later than the scan before (repeated, zero or earlier timestamps); "
      "the log's order is kept" +
      (d.clock_broken() ? "; its poses cannot be matched by time" : ""));
}

}  // namespace

const char* dataset_formats() {
  return "auto, carmen, slambot, breezyslam, mrclam, rplidar-c1, lcm";
}

Dataset read_dataset(const std::string& path, const std::string& format) {
  std::string f = format;
  if (f == "auto") {
    if (ends_with(path, ".g2o") || ends_with(path, ".g2o.gz")) {
      throw ReadError(path + ": a g2o pose graph, not a run log of scans and odometry");
    }
    if (is_lcm_log(path))
      f = "lcm";
    else if (path.find("_Odometry.dat") != std::string::npos)
      f = "mrclam";
    else if (ends_with(path, ".json"))
      f = "rplidar-c1";
    else
      f = sniff(path);
  }
  Dataset d;
  if (f == "carmen")
    d = read_carmen(path);
  else if (f == "slambot")
    d = read_slambot(path);
  else if (f == "breezyslam")
    d = read_breezyslam(path);
  else if (f == "mrclam")
    d = read_mrclam(path);
  else if (f == "rplidar-c1")
    d = read_rplidar_c1(path);
  else if (f == "lcm")
    d = read_lcm_log(path);
  else
    throw ReadError("--format '" + format + "' is not known (formats: " + dataset_formats() + ")");
  if (f == "mrclam") merge_by_time(d);
  check_times(d);
  return d;
}

}  // namespace slamnav::eval
