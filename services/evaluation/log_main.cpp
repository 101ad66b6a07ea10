// slamnav-log convert --input FILE [--format FMT] --out run.lcm
//   Writes a real dataset as an LCM log (laser_scan_t on LIDAR_SCAN, wheel_odometry_t on
//   WHEEL_ODOMETRY, with the log's own timestamps), so lcm-logplayer replays it into the
//   live services.
// slamnav-log poses --input run.lcm [--channel POSE_ESTIMATE] --out trajectory.txt
//   The pose_estimate_t messages of a recorded run as a trajectory file (t x y theta).
// slamnav-log mcap --input run.lcm --out run.mcap
//   A recorded run as MCAP with the live view's topics and schemas (docs/view.md), for
//   Foxglove and Lichtblick.
#include <spdlog/spdlog.h>
#include <lcm/lcm-cpp.hpp>

#include "bridge/mcap_export.hpp"
#include "readers.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/common/lcm_convert.hpp"
#include "slamnav/common/lcm_log.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"
#include "trajectory_io.hpp"

namespace {

// The pose_estimate_t messages on `channel` of an LCM log as a trajectory file.
void write_poses(const std::string& input, const std::string& channel, const std::string& out) {
  slamnav::LcmLogReader log(input);
  slamnav::eval::Trajectory t;
  size_t bad = 0, events = 0;
  while (const lcm::LogEvent* e = log.next()) {
    ++events;
    if (channel != e->channel) continue;
    slamnav::pose_estimate_t m;
    if (!slamnav::decode_exact(e->data, e->datalen, m)) {
      ++bad;
      continue;
    }
    t.push_back({m.utime, slamnav::from_message(m).pose});
  }
  if (events == 0)
    throw std::runtime_error(input + ": no LCM event could be read (empty or not an LCM log)");
  if (t.empty()) {
    throw std::runtime_error(
        fmt::format("{}: no pose_estimate_t on {} ({} events read, {} on that channel undecodable)",
                    input, channel, events, bad));
  }
  if (bad > 0) spdlog::warn("{}: {} messages on {} are not pose_estimate_t", input, bad, channel);
  if (log.damaged()) spdlog::warn("{}", log.damage_note());
  slamnav::eval::write_trajectory(out, t);
}

// A dataset as an LCM log with the dataset's own times.
void convert_dataset(const std::string& input, const std::string& format, const std::string& out) {
  const auto dataset = slamnav::eval::read_dataset(input, format);
  for (const auto& p : dataset.report.problems) spdlog::warn("skipped {}", p);
  lcm::LogFile log(out, "w");
  if (!log.good()) throw std::runtime_error(out + ": cannot create the LCM log");
  size_t scans = 0, odometry = 0;
  for (const auto& e : dataset.events) {
    if (e.kind == slamnav::eval::Event::Kind::kScan) {
      slamnav::write_log_event(log, slamnav::channels::kLidarScan, e.utime,
                               slamnav::to_message(e.scan), out);
      ++scans;
    } else if (e.kind == slamnav::eval::Event::Kind::kOdometry) {
      slamnav::write_log_event(
          log, slamnav::channels::kWheelOdometry, e.utime,
          slamnav::to_message(slamnav::eval::wheel_odometry_of(e.utime, e.odometry)), out);
      ++odometry;
    }
  }
  spdlog::info("{}: {} scans and {} odometry readings written to {} ({} bad lines skipped)", input,
               scans, odometry, out, dataset.report.skipped);
}

}  // namespace

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-log", [&] {
    CLI::App app{"Convert real datasets to LCM logs, and LCM logs to trajectories or MCAP"};
    app.require_subcommand(1);
    std::string input, out, format = "auto";
    auto* convert = app.add_subcommand("convert", "dataset -> LCM log");
    convert->add_option("--input", input)->required();
    convert->add_option("--format", format,
                        std::string("one of: ") + slamnav::eval::dataset_formats());
    convert->add_option("--out", out)->required();
    std::string channel = slamnav::channels::kPoseEstimate;
    auto* poses =
        app.add_subcommand("poses", "pose_estimate_t messages of an LCM log -> trajectory file");
    poses->add_option("--input", input)->required();
    poses->add_option("--channel", channel, "default POSE_ESTIMATE");
    poses->add_option("--out", out)->required();
    auto* mcap = app.add_subcommand("mcap", "LCM log -> MCAP file for Foxglove (docs/view.md)");
    mcap->add_option("--input", input)->required();
    mcap->add_option("--out", out)->required();
    slamnav::parse_options(app, argc, argv);
    if (poses->parsed()) {
      write_poses(input, channel, out);
    } else if (mcap->parsed()) {
      const auto s = slamnav::bridge::export_to_mcap(input, out);
      spdlog::info(
          "{}: {} events, {} messages written to {} ({} undecodable, {} on other channels)", input,
          s.events, s.messages, out, s.undecodable, s.ignored);
      if (s.undecodable > 0)
        spdlog::warn("{}: {} events on the view's channels could not be shown", input,
                     s.undecodable);
      if (!s.damage_note.empty()) spdlog::warn("{}", s.damage_note);
    } else {
      convert_dataset(input, format, out);
    }
    return 0;
  });
}
