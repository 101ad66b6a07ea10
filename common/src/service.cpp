#include "slamnav/common/service.hpp"

#include <cstdio>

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

int run_guarded(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const CleanExit& e) {
    return e.code;
  } catch (const CLI::ParseError& e) {
    // --help, --version and bad options: CLI11 prints them in its own format.
    CLI::App app{program};
    return app.exit(e);
  } catch (const std::exception& e) {
    // One plain line on stderr, so a user (or a deploy script) sees exactly what is wrong.
    std::fprintf(stderr, "%s: error: %s\n", program.c_str(), e.what());
    return 2;
  }
}

}  // namespace slamnav
