#pragma once
#include <string>

#include "bridge/live_view.hpp"
#include "slamnav/common/config.hpp"

namespace slamnav::bridge {

// What is wrong with a HOST:PORT text ("" when nothing).
std::string listen_problem(const std::string& listen);

struct BridgeConfig {
  std::string listen = "127.0.0.1:8765";  // HOST:PORT; 0.0.0.0:8765 for a laptop on the network
  double max_map_rate = 1.0;              // map frames per second (wall time), per map
  double max_stream_rate = 20.0;          // scan, pose, ground truth, landmark frames per second
  int max_map_cells = 25'000'000;         // a bigger occupancy_grid_t is refused
  int client_queue_kb = 8192;             // what may wait for one client before the oldest goes
  int client_bandwidth_kbps = 8000;       // bytes per second to one client, in kB/s
  std::string web_root;                   // the page's folder; "" = share/slamnav/web beside bin/

  template <class V>
  void visit(V& v) {
    v("listen", listen, listen_problem);
    v("max_map_rate", max_map_rate, config::in_range(0.01, 100.0));
    v("max_stream_rate", max_stream_rate, config::in_range(0.1, 1000.0));
    v("max_map_cells", max_map_cells, config::positive<int>());
    v("client_queue_kb", client_queue_kb, config::in_range(64, 1 << 20));
    v("client_bandwidth_kbps", client_bandwidth_kbps, config::in_range(16, 1 << 20));
    v("web_root", web_root);
  }
};

// Throws std::invalid_argument naming `listen` when it is not HOST:PORT.
BridgeServerConfig server_config(const BridgeConfig& config);
LiveViewConfig view_config(const BridgeConfig& config);

}  // namespace slamnav::bridge
