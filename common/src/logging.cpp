#include "slamnav/common/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <stdexcept>

namespace slamnav {

void init_logging(const std::string& service_name, const std::string& level) {
  const auto parsed = spdlog::level::from_str(level);
  // from_str maps anything it does not know to "off"; only "off" itself may mean off.
  if (parsed == spdlog::level::off && level != "off") {
    throw std::invalid_argument("--log-level: unknown level '" + level +
                                "' (use one of: " + kLogLevels + ")");
  }
  auto logger = spdlog::stderr_color_mt(service_name);
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%n] [%^%l%$] %v");
  logger->set_level(parsed);
  spdlog::set_default_logger(logger);
}

}  // namespace slamnav
