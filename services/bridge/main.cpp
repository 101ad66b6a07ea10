// slamnav-bridge: the live view. Serves the LCM channels over WebSocket in the Foxglove
// WebSocket protocol (Foxglove, Lichtblick, and the page it serves at /), and publishes the
// navigation commands its clients send.
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <climits>
#include <cmath>
#include <optional>

#include "bridge/bridge_config.hpp"
#include "bridge/bridge_server.hpp"
#include "bridge/foxglove_messages.hpp"
#include "bridge/live_view.hpp"
#include "bridge/wakeup_queue.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/process_stats.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/common/time_units.hpp"

namespace {

using slamnav::bridge::BridgeConfig;
using slamnav::bridge::ClientPublication;

// Wires LCM to the live view and the server, and the clients' commands back to LCM.
class BridgeService {
 public:
  BridgeService(const BridgeConfig& config, slamnav::LcmNode& node)
      : node_(node),
        server_(slamnav::bridge::server_config(config), slamnav::bridge::live_view_channels(),
                [this](ClientPublication p) { publications_.push(std::move(p)); }),
        view_(slamnav::bridge::view_config(config),
              {[this](uint32_t id, uint64_t ns, std::string payload) {
                 server_.publish(id, ns, std::move(payload));
               },
               [this](uint32_t id) { return server_.has_subscribers(id); },
               [] { return slamnav::to_seconds(slamnav::monotonic_us()); }}) {
    slamnav::bridge::for_each_input(
        [this](const char* channel, auto method) { node_.subscribe(channel, &view_, method); });
    node_.watch_fd(publications_.fd(), [this] { publish_commands(); });
    node_.every(1.0, [this] { update_detail(); });
    server_.start();
    spdlog::info("live view on http://{}:{}/ (Foxglove: ws://{}:{})",
                 config.listen.substr(0, config.listen.rfind(':')), server_.port(),
                 config.listen.substr(0, config.listen.rfind(':')), server_.port());
    node_.set_state(slamnav::service_status_t::STATE_OK);
  }

  // The map rate limit runs on the wall clock, between LCM messages: the loop wakes up for a
  // held-back map when it is due, and otherwise only for messages and the node's own timers.
  int run() {
    while (node_.spin_once(wait_ms())) view_.tick();
    server_.stop();
    return 0;
  }

 private:
  int wait_ms() const {
    const std::optional<double> due_s = view_.seconds_until_map_due();
    return due_s ? static_cast<int>(std::ceil(*due_s * 1000.0)) : INT_MAX;
  }

  void publish_commands() {
    for (const ClientPublication& p : publications_.take_all()) {
      try {
        node_.publish(slamnav::channels::kNavigationCommand,
                      slamnav::bridge::command_from_client(p.topic, p.payload, node_.now_utime()));
      } catch (const std::exception& e) {
        node_.report_error("a client's message on '" + p.topic + "' was refused: " + e.what());
      }
    }
  }

  void update_detail() {
    const auto s = server_.stats();
    node_.set_detail(fmt::format(
        "port={} clients={} frames_sent={} frames_dropped={} queued_kb={} protocol_errors={} "
        "maps_sent={} maps_unchanged={}",
        server_.port(), s.clients, s.frames_sent, s.frames_dropped, s.queued_bytes / 1024,
        s.protocol_errors, view_.maps_sent(), view_.maps_unchanged()));
  }

  slamnav::LcmNode& node_;
  slamnav::bridge::WakeupQueue<ClientPublication> publications_;
  slamnav::bridge::BridgeServer server_;
  slamnav::bridge::LiveView view_;
};

}  // namespace

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-bridge", [&] {
    CLI::App app{"Live view: the LCM channels over WebSocket (Foxglove protocol) and a page at /"};
    slamnav::ServiceOptions options;
    slamnav::add_service_options(app, options);
    std::string listen;
    app.add_option("--listen", listen,
                   "HOST:PORT to serve on (overrides the config's 'listen'; 0.0.0.0:8765 for "
                   "the network)");
    slamnav::parse_options(app, argc, argv);

    auto config = slamnav::start_service<BridgeConfig>("bridge", options);
    if (!listen.empty()) config.listen = listen;
    slamnav::LcmNode node("bridge", slamnav::resolve_lcm_url(options.lcm_url));
    slamnav::LcmNode::install_signal_handlers();
    BridgeService service(config, node);
    return service.run();
  });
}
