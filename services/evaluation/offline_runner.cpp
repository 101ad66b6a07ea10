#include "offline_runner.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "slamnav/common/percentile.hpp"
#include "slamnav/common/process_stats.hpp"
#include "slamnav/common/scan_hold.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav::eval {

RunResult run_offline(const Dataset& dataset, OfflineMethod& method,
                      const std::function<void(size_t, size_t)>& progress) {
  RunResult result;
  const bool has_scans = dataset.scan_count() > 0;
  const int64_t start = monotonic_us();
  int64_t next_progress = start + 2'000'000;
  // Scans wait for the odometry of their time as the services hold them (scan_hold.hpp).
  ScanHold hold;
  const auto handle = [&](const LaserScan& scan) {
    const int64_t t0 = monotonic_us();
    const Pose2 pose = method.on_scan(scan);
    result.update_ms.push_back(static_cast<double>(monotonic_us() - t0) / 1e3);
    result.trajectory.push_back({scan.utime, pose});
  };
  for (size_t i = 0; i < dataset.events.size(); ++i) {
    const Event& e = dataset.events[i];
    const int64_t t0 = monotonic_us();
    switch (e.kind) {
      case Event::Kind::kOdometry:
        method.on_odometry(e.utime, e.odometry);
        if (const auto scan = hold.on_odometry(e.utime)) handle(*scan);
        break;
      case Event::Kind::kScan:
        for (const LaserScan& scan : hold.on_scan(e.scan)) handle(scan);
        break;
      case Event::Kind::kLandmarks: {
        const Pose2 pose = method.on_landmarks(e.utime, e.landmarks);
        if (!has_scans) {
          result.update_ms.push_back(static_cast<double>(monotonic_us() - t0) / 1e3);
          result.trajectory.push_back({e.utime, pose});
        }
        break;
      }
    }
    if (progress && monotonic_us() >= next_progress) {
      progress(i + 1, dataset.events.size());
      next_progress += 2'000'000;
    }
  }
  if (const auto scan = hold.flush()) handle(*scan);
  if (const auto corrected = method.finish()) {
    if (corrected->size() != result.trajectory.size())
      throw std::logic_error("the method corrected " + std::to_string(corrected->size()) +
                             " poses of " + std::to_string(result.trajectory.size()));
    for (size_t i = 0; i < corrected->size(); ++i) result.trajectory[i].pose = (*corrected)[i];
  }
  result.wall_s = to_seconds(monotonic_us() - start);
  result.counts = method.counts();
  return result;
}

std::string stats_json(const Dataset& dataset, const RunResult& result, const std::string& method) {
  nlohmann::json j;
  j["method"] = method;
  j["input"] = dataset.source;
  j["format"] = dataset.format;
  j["scans"] = dataset.scan_count();
  j["poses"] = result.trajectory.size();
  j["lines"] = dataset.report.lines;
  j["skipped_lines"] = dataset.report.skipped;
  j["problems"] = dataset.report.problems;
  j["warnings"] = dataset.report.warnings;
  j["data_duration_s"] = dataset.duration_s();
  j["wall_time_s"] = result.wall_s;
  j["realtime_factor"] = result.wall_s > 0.0 ? dataset.duration_s() / result.wall_s : 0.0;
  j["per_scan_ms"] = {
      {"median", percentile(result.update_ms, 0.5)},
      {"p95", percentile(result.update_ms, 0.95)},
      {"max", result.update_ms.empty()
                  ? 0.0
                  : *std::max_element(result.update_ms.begin(), result.update_ms.end())}};
  j["peak_rss_mb"] = peak_resident_mb();
  j["counts"] = nlohmann::json::object();
  for (const auto& [name, n] : result.counts) j["counts"][name] = n;
  return j.dump(2) + "\n";
}

}  // namespace slamnav::eval
