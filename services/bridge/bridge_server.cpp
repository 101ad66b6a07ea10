#include "bridge/bridge_server.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "bridge/client_queue.hpp"
#include "slamnav/common/process_stats.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav::bridge {

namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;

// How often queued frames are retried for clients whose socket or budget was full.
constexpr auto kFlushPeriod = std::chrono::milliseconds(20);

struct ClientState {
  explicit ClientState(const BridgeServerConfig& c)
      : queue(c.client_queue_bytes, c.client_bytes_per_second, c.client_burst_bytes) {}
  ClientQueue queue;
  std::map<uint32_t, uint32_t> subscription_of_channel;
  std::map<uint32_t, uint32_t> channel_of_subscription;
  std::map<uint32_t, Channel> advertised;  // the client's own channels (clientPublish)
};

// The page's files: a plain name in web_root (no folders, no dot files), "/" is index.html.
std::string page_file_name(const std::string& resource) {
  std::string name = resource.substr(0, resource.find('?'));
  if (name == "/") return "index.html";
  name = name.substr(1);
  if (name.empty() || name[0] == '.') return "";
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
      return "";
  return name;
}

const char* content_type(const std::string& name) {
  const auto ends_with = [&](const char* suffix) {
    const std::string s(suffix);
    return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  if (ends_with(".html")) return "text/html; charset=utf-8";
  if (ends_with(".js")) return "text/javascript; charset=utf-8";
  if (ends_with(".css")) return "text/css; charset=utf-8";
  if (ends_with(".png")) return "image/png";
  return "application/octet-stream";
}

}  // namespace

struct BridgeServer::Impl {
  BridgeServerConfig config;
  std::map<uint32_t, ServerChannel> channels;
  std::function<void(ClientPublication)> on_publication;
  Server server;
  std::thread thread;
  std::unique_ptr<asio::steady_timer> flush_timer;
  bool flush_armed = false;
  std::map<Handle, ClientState, std::owner_less<Handle>> clients;  // server thread only
  std::map<uint32_t, std::pair<uint64_t, std::string>> latest;     // latest_only channels
  std::map<uint32_t, std::atomic<int>> subscribers;                // keys fixed at construction
  std::atomic<uint64_t> frames_sent{0};
  std::atomic<uint64_t> frames_dropped{0};
  std::atomic<uint64_t> protocol_errors{0};
  std::atomic<uint64_t> queued_bytes{0};
  std::atomic<uint64_t> client_count{0};

  void install_handlers() {
    server.clear_access_channels(websocketpp::log::alevel::all);
    server.clear_error_channels(websocketpp::log::elevel::all);
    server.set_validate_handler([this](Handle h) { return accept_subprotocol(h); });
    server.set_open_handler([this](Handle h) { open(h); });
    server.set_close_handler([this](Handle h) { close(h); });
    server.set_fail_handler([this](Handle h) { close(h); });
    server.set_message_handler(
        [this](Handle h, Server::message_ptr m) { receive(h, m->get_opcode(), m->get_payload()); });
    server.set_http_handler([this](Handle h) { serve_page(h); });
  }

  bool accept_subprotocol(Handle h) {
    const auto con = server.get_con_from_hdl(h);
    for (const std::string& p : con->get_requested_subprotocols()) {
      if (p != kSubprotocol) continue;
      con->select_subprotocol(p);
      return true;
    }
    spdlog::warn("bridge: refused a WebSocket client from {} that does not speak {}",
                 con->get_remote_endpoint(), kSubprotocol);
    return false;
  }

  void open(Handle h) {
    clients.emplace(h, ClientState(config));
    client_count = clients.size();
    std::vector<Channel> list;
    for (const auto& [id, c] : channels) list.push_back(c.channel);
    send_text(h, server_info(
                     "slamnav-bridge", {"clientPublish"}, {"json"},
                     std::to_string(std::chrono::system_clock::now().time_since_epoch().count())));
    send_text(h, advertise(list));
  }

  void close(Handle h) {
    const auto it = clients.find(h);
    if (it == clients.end()) return;
    for (const auto& [channel, sub] : it->second.subscription_of_channel) --subscribers.at(channel);
    clients.erase(it);
    client_count = clients.size();
  }

  void send_text(Handle h, const std::string& text) {
    std::error_code ec;
    server.send(h, text, websocketpp::frame::opcode::text, ec);
  }

  void receive(Handle h, websocketpp::frame::opcode::value opcode, const std::string& bytes) {
    const auto it = clients.find(h);
    if (it == clients.end()) return;
    try {
      if (opcode == websocketpp::frame::opcode::text)
        handle_request(h, it->second, parse_client_text(bytes));
      else
        handle_publication(it->second, parse_client_binary(bytes));
    } catch (const std::exception& e) {
      ++protocol_errors;
      spdlog::warn("bridge: client {}: {}", server.get_con_from_hdl(h)->get_remote_endpoint(),
                   e.what());
      send_text(h, status(kStatusError, e.what()));
    }
  }

  void handle_request(Handle h, ClientState& client, const ClientRequest& request) {
    using Op = ClientRequest::Op;
    if (request.op == Op::kSubscribe) {
      for (const Subscription& s : request.subscriptions) subscribe(h, client, s);
    } else if (request.op == Op::kUnsubscribe) {
      for (uint32_t id : request.ids) {
        const auto sub = client.channel_of_subscription.find(id);
        if (sub == client.channel_of_subscription.end()) continue;
        --subscribers.at(sub->second);
        client.subscription_of_channel.erase(sub->second);
        client.channel_of_subscription.erase(sub);
      }
    } else if (request.op == Op::kAdvertise) {
      for (const Channel& c : request.channels) client.advertised[c.id] = c;
    } else {
      for (uint32_t id : request.ids) client.advertised.erase(id);
    }
  }

  void subscribe(Handle h, ClientState& client, const Subscription& s) {
    if (!channels.count(s.channel_id)) {
      send_text(h, status(kStatusWarning,
                          "channel " + std::to_string(s.channel_id) + " is not advertised"));
      return;
    }
    if (client.channel_of_subscription.count(s.id) ||
        client.subscription_of_channel.count(s.channel_id)) {
      send_text(h, status(kStatusWarning, "subscription " + std::to_string(s.id) +
                                              " or its channel is already in use"));
      return;
    }
    client.channel_of_subscription[s.id] = s.channel_id;
    client.subscription_of_channel[s.channel_id] = s.id;
    ++subscribers.at(s.channel_id);
    const auto newest = latest.find(s.channel_id);
    if (newest == latest.end()) return;
    client.queue.push(
        {s.channel_id, message_data(s.id, newest->second.first, newest->second.second)}, true);
    flush(h, client);
  }

  void handle_publication(ClientState& client, ClientMessage message) {
    const auto channel = client.advertised.find(message.channel_id);
    if (channel == client.advertised.end())
      throw ProtocolError("client channel " + std::to_string(message.channel_id) +
                          " was not advertised");
    on_publication(
        {channel->second.topic, channel->second.schema_name, std::move(message.payload)});
  }

  void deliver(uint32_t channel_id, uint64_t time_ns, const std::string& payload) {
    const bool latest_only = channels.at(channel_id).latest_only;
    if (latest_only) latest[channel_id] = {time_ns, payload};
    for (auto& [h, client] : clients) {
      const auto sub = client.subscription_of_channel.find(channel_id);
      if (sub == client.subscription_of_channel.end()) continue;
      const uint64_t dropped_before = client.queue.dropped();
      client.queue.push({channel_id, message_data(sub->second, time_ns, payload)}, latest_only);
      frames_dropped += client.queue.dropped() - dropped_before;
      flush(h, client);
    }
    count_queued_bytes();
  }

  // Sends what the socket and the budget allow; what is left is retried by the timer.
  void flush(Handle h, ClientState& client) {
    std::error_code ec;
    const auto con = server.get_con_from_hdl(h, ec);
    if (ec) return;
    const double now = to_seconds(monotonic_us());
    while (con->get_buffered_amount() < config.client_in_flight_bytes) {
      auto frame = client.queue.pop(now);
      if (!frame) break;
      con->send(frame->bytes, websocketpp::frame::opcode::binary);
      ++frames_sent;
    }
    if (!client.queue.empty()) arm_flush_timer();
  }

  // The timer runs only while some client has a backlog: an idle bridge does not wake up.
  void arm_flush_timer() {
    if (flush_armed) return;
    flush_armed = true;
    flush_timer->expires_after(kFlushPeriod);
    flush_timer->async_wait([this](const std::error_code& ec) {
      flush_armed = false;
      if (!ec) flush_all();
    });
  }

  void flush_all() {
    for (auto& [h, client] : clients)
      if (!client.queue.empty()) flush(h, client);
    count_queued_bytes();
  }

  void count_queued_bytes() {
    uint64_t queued = 0;
    for (const auto& [h, client] : clients) queued += client.queue.queued_bytes();
    queued_bytes = queued;
  }

  void serve_page(Handle h) {
    const auto con = server.get_con_from_hdl(h);
    const std::string name = page_file_name(con->get_resource());
    std::ifstream file;
    if (!config.web_root.empty() && !name.empty()) file.open(config.web_root + "/" + name);
    if (!file.is_open()) {
      con->set_status(websocketpp::http::status_code::not_found);
      con->set_body("not found\n");
      return;
    }
    std::ostringstream body;
    body << file.rdbuf();
    con->set_status(websocketpp::http::status_code::ok);
    con->append_header("Content-Type", content_type(name));
    con->append_header("Cache-Control", "no-cache");
    con->set_body(body.str());
  }
};

BridgeServer::BridgeServer(BridgeServerConfig config, std::vector<ServerChannel> channels,
                           std::function<void(ClientPublication)> on_publication)
    : impl_(std::make_unique<Impl>()) {
  impl_->config = std::move(config);
  for (auto& c : channels) {
    impl_->subscribers[c.channel.id] = 0;
    impl_->channels.emplace(c.channel.id, std::move(c));
  }
  impl_->on_publication = std::move(on_publication);
}

BridgeServer::~BridgeServer() {
  stop();
}

void BridgeServer::start() {
  Impl& s = *impl_;
  const std::string address = s.config.host + ":" + std::to_string(s.config.port);
  std::error_code ec;
  s.server.init_asio(ec);
  if (!ec) s.server.set_reuse_addr(true);
  s.install_handlers();
  const auto ip = asio::ip::make_address(s.config.host, ec);
  if (ec) throw std::runtime_error("bridge: listen address '" + s.config.host + "' is not an IP");
  s.server.listen(asio::ip::tcp::endpoint(ip, static_cast<uint16_t>(s.config.port)), ec);
  if (ec) throw std::runtime_error("bridge: cannot listen on " + address + ": " + ec.message());
  port_ = s.server.get_local_endpoint(ec).port();
  s.server.start_accept(ec);
  if (ec) throw std::runtime_error("bridge: cannot accept on " + address + ": " + ec.message());
  s.flush_timer = std::make_unique<asio::steady_timer>(s.server.get_io_service());
  s.thread = std::thread([&s] { s.server.run(); });
}

void BridgeServer::stop() {
  if (!impl_->thread.joinable()) return;
  impl_->server.stop();
  impl_->thread.join();
}

void BridgeServer::publish(uint32_t channel_id, uint64_t time_ns, std::string payload) {
  if (!impl_->channels.count(channel_id))
    throw std::invalid_argument("bridge: channel " + std::to_string(channel_id) +
                                " was never advertised");
  asio::post(impl_->server.get_io_service(),
             [s = impl_.get(), channel_id, time_ns, payload = std::move(payload)] {
               s->deliver(channel_id, time_ns, payload);
             });
}

bool BridgeServer::has_subscribers(uint32_t channel_id) const {
  const auto it = impl_->subscribers.find(channel_id);
  return it != impl_->subscribers.end() && it->second > 0;
}

BridgeStats BridgeServer::stats() const {
  return {impl_->client_count, impl_->frames_sent, impl_->frames_dropped, impl_->protocol_errors,
          impl_->queued_bytes};
}

}  // namespace slamnav::bridge
