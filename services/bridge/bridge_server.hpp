#pragma once
// The WebSocket side of slamnav-bridge: a Foxglove WebSocket protocol server (websocketpp on
// standalone asio, in a thread of its own) that advertises a fixed set of channels, sends
// each client what it subscribed to through its own ClientQueue, serves the view's page over
// HTTP on the same port, and hands what clients publish to a callback. No LCM here: the
// service's main feeds publish() and takes the clients' messages.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bridge/foxglove_protocol.hpp"

namespace slamnav::bridge {

struct BridgeServerConfig {
  std::string host = "127.0.0.1";
  int port = 8765;  // 0 = any free port (tests)
  size_t client_queue_bytes = 8 << 20;
  double client_bytes_per_second = 8e6;
  double client_burst_bytes = 4e6;
  size_t client_in_flight_bytes = 1 << 20;  // handed to the socket but not yet written
  std::string web_root;                     // folder of the page; "" = no page
};

struct ServerChannel {
  Channel channel;
  // A queued frame is replaced by a newer one, and the newest is kept for (and sent to) a
  // client that subscribes later: maps, which may not change again for a long time.
  bool latest_only = false;
};

// A message a client published on one of its advertised channels.
struct ClientPublication {
  std::string topic;
  std::string schema_name;
  std::string payload;
};

struct BridgeStats {
  uint64_t clients = 0;
  uint64_t frames_sent = 0;
  uint64_t frames_dropped = 0;
  uint64_t protocol_errors = 0;
  uint64_t queued_bytes = 0;  // over all clients, at the last send
};

class BridgeServer {
 public:
  // `on_publication` runs on the server's thread.
  BridgeServer(BridgeServerConfig config, std::vector<ServerChannel> channels,
               std::function<void(ClientPublication)> on_publication);
  ~BridgeServer();
  BridgeServer(const BridgeServer&) = delete;
  BridgeServer& operator=(const BridgeServer&) = delete;

  // Binds and starts the thread. Throws std::runtime_error naming the address on failure.
  void start();
  void stop();
  // The port bound (the configured one, or the kernel's choice for 0).
  uint16_t port() const { return port_; }

  // From any thread: the payload goes to every client subscribed to the channel.
  void publish(uint32_t channel_id, uint64_t time_ns, std::string payload);
  // From any thread: whether some client is subscribed to the channel now.
  bool has_subscribers(uint32_t channel_id) const;
  BridgeStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  uint16_t port_ = 0;
};

}  // namespace slamnav::bridge
