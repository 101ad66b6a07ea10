#include "bridge/bridge_config.hpp"

#include <limits.h>
#include <unistd.h>

#include <stdexcept>

namespace slamnav::bridge {

namespace {

// The installed layout: bin/slamnav-bridge and share/slamnav/web (the build tree mirrors it).
std::string web_root_beside_executable() {
  char path[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof(path) - 1);
  if (n <= 0) return "";
  const std::string exe(path, static_cast<size_t>(n));
  const std::string bin_dir = exe.substr(0, exe.rfind('/'));
  return bin_dir.substr(0, bin_dir.rfind('/')) + "/share/slamnav/web";
}

}  // namespace

std::string listen_problem(const std::string& listen) {
  const auto colon = listen.rfind(':');
  if (colon == std::string::npos || colon == 0) return "expected HOST:PORT, e.g. 127.0.0.1:8765";
  const std::string port = listen.substr(colon + 1);
  if (port.empty() || port.size() > 5 ||
      port.find_first_not_of("0123456789") != std::string::npos || std::stoi(port) > 65535)
    return "the port must be a number from 0 to 65535";
  return "";
}

BridgeServerConfig server_config(const BridgeConfig& config) {
  const std::string problem = listen_problem(config.listen);
  if (!problem.empty()) throw std::invalid_argument("listen '" + config.listen + "': " + problem);
  const auto colon = config.listen.rfind(':');
  BridgeServerConfig s;
  s.host = config.listen.substr(0, colon);
  s.port = std::stoi(config.listen.substr(colon + 1));
  s.client_queue_bytes = static_cast<size_t>(config.client_queue_kb) * 1024;
  s.client_bytes_per_second = config.client_bandwidth_kbps * 1000.0;
  s.client_burst_bytes = s.client_bytes_per_second / 2;
  s.web_root = config.web_root.empty() ? web_root_beside_executable() : config.web_root;
  return s;
}

LiveViewConfig view_config(const BridgeConfig& config) {
  LiveViewConfig view;
  view.max_map_rate = config.max_map_rate;
  view.max_stream_rate = config.max_stream_rate;
  view.max_map_cells = config.max_map_cells;
  return view;
}

}  // namespace slamnav::bridge
