// slamnav-log convert --input FILE [--format FMT] --out run.lcm
// Writes a real dataset as an LCM log (laser_scan_t on LIDAR_SCAN, wheel_odometry_t on
// WHEEL_ODOMETRY, with the log's own timestamps), so lcm-logplayer replays it into the
// live services.
#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include "readers.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/common/lcm_convert.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/wheel_odometry_t.hpp"


int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-log", [&] {
    CLI::App app{"Convert real datasets to LCM logs"};
    app.require_subcommand(1);
    std::string input, out, format = "auto";
    auto* convert = app.add_subcommand("convert", "dataset -> LCM log");
    convert->add_option("--input", input)->required();
    convert->add_option("--format", format, std::string("one of: ") + slamnav::eval::dataset_formats());
    convert->add_option("--out", out)->required();
    app.parse(argc, argv);

    const auto dataset = slamnav::eval::read_dataset(input, format);
    for (const auto& p : dataset.report.problems) spdlog::warn("skipped {}", p);
    lcm::LogFile log(out, "w");
    if (!log.good()) throw std::runtime_error(out + ": cannot create the LCM log");
    size_t scans = 0, odometry = 0;
    for (const auto& e : dataset.events) {
      if (e.kind == slamnav::eval::Event::Kind::kScan) {
        slamnav::write_log_event(log, slamnav::channels::kLidarScan, e.utime, slamnav::to_message(e.scan), out);
        ++scans;
      } else if (e.kind == slamnav::eval::Event::Kind::kOdometry) {
        slamnav::wheel_odometry_t m{};
        m.utime = e.utime;
        m.left_distance = e.odometry.left_distance;
        m.right_distance = e.odometry.right_distance;
        m.x = e.odometry.pose.x;
        m.y = e.odometry.pose.y;
        m.theta = e.odometry.pose.theta;
        m.v = e.odometry.v;
        m.omega = e.odometry.omega;
        slamnav::write_log_event(log, slamnav::channels::kWheelOdometry, e.utime, m, out);
        ++odometry;
      }
    }
    spdlog::info("{}: {} scans and {} odometry readings written to {} ({} bad lines skipped)", input, scans,
                 odometry, out, dataset.report.skipped);
    return 0;
  });
}
