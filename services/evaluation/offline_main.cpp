// slamnav-offline --method METHOD --input FILE [--format FMT] [--config FILE] --out DIR
// Runs a method over a recorded log as fast as possible; writes DIR/trajectory.txt,
// DIR/stats.json and the method's own outputs (map, landmarks).
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "offline_methods.hpp"
#include "readers.hpp"
#include "slamnav/common/atomic_file.hpp"
#include "slamnav/common/logging.hpp"
#include "slamnav/common/service.hpp"
#include "trajectory_io.hpp"

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-offline", [&] {
    CLI::App app{"Run a localisation method over a recorded log"};
    std::string method, input, out, config_path, log_level = "info";
    std::string format = "auto";
    app.add_option("--method", method, "one of: " + slamnav::eval::offline_method_names())
        ->required();
    app.add_option("--input", input, "the log")->required();
    app.add_option("--format", format, std::string("one of: ") + slamnav::eval::dataset_formats());
    app.add_option("--config", config_path, "YAML: odometry_noise and the methods' settings");
    app.add_option("--out", out, "output folder (created)")->required();
    app.add_option("--log-level", log_level, std::string("one of: ") + slamnav::kLogLevels);
    slamnav::parse_options(app, argc, argv);
    slamnav::init_logging("offline", log_level);

    const auto config = slamnav::config::load_file<slamnav::eval::OfflineConfig>(config_path);
    // An unknown name is reported before a long read. A log with a broken clock is the
    // mapper's to find out (ClockCheck), as it does live.
    const auto& make_method = slamnav::eval::offline_method(method);
    auto dataset = slamnav::eval::read_dataset(input, format);
    auto runner = make_method(config);
    if (runner->needs_scans() && dataset.scan_count() == 0) {
      throw std::runtime_error(input + ": no laser scans, and method " + method +
                               " localises by matching them");
    }
    for (const auto& p : dataset.report.problems) spdlog::warn("skipped {}", p);
    for (const auto& w : dataset.report.warnings) spdlog::warn("{}", w);
    if (dataset.report.skipped > dataset.report.problems.size()) {
      spdlog::warn("... {} bad lines skipped in all", dataset.report.skipped);
    }
    slamnav::eval::add_odometry_noise(dataset, config.odometry_noise);

    const auto result = slamnav::eval::run_offline(dataset, *runner, [](size_t done, size_t all) {
      std::fprintf(stderr, "slamnav-offline: %zu of %zu events (%.0f %%)\n", done, all,
                   100.0 * done / all);
    });
    std::filesystem::create_directories(out);
    slamnav::eval::write_trajectory(out + "/trajectory.txt", result.trajectory);
    slamnav::write_text_atomically(out + "/stats.json",
                                   slamnav::eval::stats_json(dataset, result, method));
    runner->write_outputs(out);
    spdlog::info("{}: {} scans, {} poses, {} bad lines skipped, {:.2f} s -> {}", input,
                 dataset.scan_count(), result.trajectory.size(), dataset.report.skipped,
                 result.wall_s, out);
    return 0;
  });
}
