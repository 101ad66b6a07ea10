#pragma once
#include <string>

namespace slamnav {

// The names accepted by --log-level, in spdlog's order.
inline constexpr const char* kLogLevels = "trace, debug, info, warn, error, critical, off";

// Sets spdlog's default logger: stderr, "[time] [service] [level] message", at `level`.
// Throws std::invalid_argument naming the bad level.
void init_logging(const std::string& service_name, const std::string& level);

}  // namespace slamnav
