#include "slamnav/common/service.hpp"

#include <cstdio>
#include <stdexcept>

#include "slamnav/common/lcm_node.hpp"

namespace slamnav {

void add_service_options(CLI::App& app, ServiceOptions& options) {
  app.add_option("--config", options.config_path, "YAML config file (default: built-in defaults)");
  app.add_option("--lcm-url", options.lcm_url,
                 std::string("LCM URL (default: $LCM_DEFAULT_URL, else ") + kDefaultLcmUrl + ")");
  app.add_option("--log-level", options.log_level, std::string("one of: ") + kLogLevels);
  app.add_flag("--check-config", options.check_config,
               "validate the config, print the effective config (defaults included) and exit");
}

namespace {

// Help shows each option's default: its bound variable's value before parsing.
void capture_defaults(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) option->capture_default_str();
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) capture_defaults(*sub);
}

}  // namespace

void parse_options(CLI::App& app, int argc, char** argv) {
  capture_defaults(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0: the parsed app prints them.
    if (e.get_exit_code() == 0) throw CleanExit{app.exit(e)};
    // CLI11 checks required options before it complains of unknown ones: a mistyped option
    // would read as "--input is required". Name what was not understood first.
    const auto unknown = app.remaining(true);
    if (!unknown.empty())
      throw std::invalid_argument("unknown option or argument '" + unknown.front() +
                                  "' (see --help)");
    throw;
  }
}

int run_guarded(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const CleanExit& e) {
    return e.code;
  } catch (const std::exception& e) {
    // One plain line on stderr, so a user (or a deploy script) sees exactly what is wrong.
    std::fprintf(stderr, "%s: error: %s\n", program.c_str(), e.what());
    return 2;
  }
}

}  // namespace slamnav
