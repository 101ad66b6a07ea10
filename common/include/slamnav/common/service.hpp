#pragma once
// What every service's main shares: the standard options, start-up, and one-line fatal errors.
//
//   int main(int argc, char** argv) {
//     return slamnav::run_guarded("slamnav-lidar", [&] {
//       CLI::App app{"RPLIDAR reader"};
//       slamnav::ServiceOptions options;
//       slamnav::add_service_options(app, options);
//       slamnav::parse_options(app, argc, argv);
//       auto config = slamnav::start_service<LidarConfig>("lidar", options);
//       slamnav::LcmNode node("lidar", slamnav::resolve_lcm_url(options.lcm_url));
//       ...
//       return node.run();
//     });
//   }
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <functional>
#include <string>

#include "slamnav/common/config.hpp"
#include "slamnav/common/logging.hpp"

namespace slamnav {

struct ServiceOptions {
  std::string config_path;  // "" = defaults
  std::string lcm_url;      // "" = $LCM_DEFAULT_URL or the local-only default
  std::string log_level = "info";
  bool check_config = false;  // print the effective config and exit
};

// Thrown to end main early and cleanly with `code` (e.g. after --check-config).
struct CleanExit {
  int code = 0;
};

void add_service_options(CLI::App& app, ServiceOptions& options);

// Parses the command line into `app`. --help (of the program or of a subcommand) prints that
// app's options with their defaults and ends main with 0 (CleanExit); a bad option throws the
// CLI::ParseError, which run_guarded reports.
void parse_options(CLI::App& app, int argc, char** argv);

// Runs `body`; any exception (a bad option included) is printed as one line
// "<program>: error: <what>" and gives exit code 2.
int run_guarded(const std::string& program, const std::function<int()>& body);

// Sets up logging, loads and validates the config, and logs the effective config once.
// With --check-config it prints the effective config on stdout and ends main (CleanExit).
template <class C>
C start_service(const std::string& name, const ServiceOptions& options) {
  init_logging(name, options.log_level);
  C config = config::load_file<C>(options.config_path);
  if (options.check_config) {
    std::printf("%s\n", config::to_yaml(config).c_str());
    throw CleanExit{0};
  }
  spdlog::info("config ({}):\n{}", options.config_path.empty() ? "defaults" : options.config_path,
               config::to_yaml(config));
  return config;
}

}  // namespace slamnav
