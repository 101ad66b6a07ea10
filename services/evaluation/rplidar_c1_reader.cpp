// RPLIDAR C1 static scans (TAU-CGL rplidar_recorder): {"dev1": [[range_m, angle_rad], ...]}.
// No time and no motion: each device's scan becomes one scan, one second apart, in the
// order of the file. Angles are kept as recorded.
#include <fstream>
#include <nlohmann/json.hpp>

#include "readers.hpp"

namespace slamnav::eval {

Dataset read_rplidar_c1(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ReadError(path + ": cannot open");
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ReadError(path + ": not valid JSON: " + e.what());
  }
  if (!root.is_object()) throw ReadError(path + ": expected an object of device -> scan");
  Dataset d;
  d.source = path;
  d.format = "rplidar-c1";
  int64_t utime = 0;
  for (const auto& [device, samples] : root.items()) {
    ++d.report.lines;
    if (!samples.is_array()) {
      d.report.skip(path, d.report.lines, "device " + device + ": not a list of [range, angle]");
      continue;
    }
    Event e;
    e.kind = Event::Kind::kScan;
    e.utime = utime;
    e.scan.utime = utime;
    e.scan.sensor = device;
    e.scan.range_max = 12.0f;
    for (const auto& s : samples) {
      if (!s.is_array() || s.size() != 2 || !s[0].is_number() || !s[1].is_number()) {
        ++d.report.skipped;
        continue;
      }
      const double r = s[0].get<double>();
      if (r > 0.0 && std::isfinite(r))
        e.scan.push_back(static_cast<float>(r), static_cast<float>(s[1].get<double>()), 0);
    }
    d.events.push_back(std::move(e));
    utime += 1'000'000;
  }
  if (d.events.empty()) throw ReadError(path + ": no device scans in this file");
  return d;
}

}  // namespace slamnav::eval
