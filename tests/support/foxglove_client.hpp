#pragma once
// A Foxglove WebSocket protocol client for the tests: connects with the subprotocol, keeps
// every text and binary message it receives, and sends requests. Runs its own asio thread.
#include <nlohmann/json.hpp>

#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include "bridge/foxglove_protocol.hpp"
#include "wait_for.hpp"

namespace slamnav::testing {

class FoxgloveClient {
 public:
  explicit FoxgloveClient(const std::string& url, bool offer_subprotocol = true) {
    client_.clear_access_channels(websocketpp::log::alevel::all);
    client_.clear_error_channels(websocketpp::log::elevel::all);
    client_.init_asio();
    client_.set_open_handler([this](websocketpp::connection_hdl) { opened_ = true; });
    client_.set_fail_handler([this](websocketpp::connection_hdl) { failed_ = true; });
    client_.set_close_handler([this](websocketpp::connection_hdl) { closed_ = true; });
    client_.set_message_handler([this](websocketpp::connection_hdl, Client::message_ptr m) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (m->get_opcode() == websocketpp::frame::opcode::text) {
        texts_.push_back(nlohmann::json::parse(m->get_payload()));
        return;
      }
      frames_.push_back(bridge::parse_message_data(m->get_payload()));
      arrivals_us_.push_back(monotonic_us());
    });
    std::error_code ec;
    connection_ = client_.get_connection(url, ec);
    if (ec) throw std::runtime_error("cannot make a connection to " + url + ": " + ec.message());
    if (offer_subprotocol) connection_->add_subprotocol(bridge::kSubprotocol);
    client_.connect(connection_);
    thread_ = std::thread([this] { client_.run(); });
  }
  ~FoxgloveClient() {
    client_.stop();
    thread_.join();
  }

  bool wait_open(double seconds = 10.0) {
    return wait_for([&] { return opened_ || failed_; }, seconds) && opened_;
  }
  bool failed() const { return failed_; }

  void send_text(const nlohmann::json& message) {
    client_.send(connection_, message.dump(), websocketpp::frame::opcode::text);
  }
  void send_binary(const std::string& bytes) {
    client_.send(connection_, bytes, websocketpp::frame::opcode::binary);
  }

  // The first text message with this op, once one arrived within `seconds`.
  nlohmann::json wait_text(const std::string& op, double seconds = 10.0) {
    nlohmann::json found;
    wait_for(
        [&] {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const auto& t : texts_) {
            if (t.value("op", "") != op) continue;
            found = t;
            return true;
          }
          return false;
        },
        seconds);
    return found;
  }

  size_t count_text(const std::string& op) {
    std::lock_guard<std::mutex> lock(mutex_);
    size_t n = 0;
    for (const auto& t : texts_) n += t.value("op", "") == op;
    return n;
  }

  // Returns once the server has handled everything sent before: the server answers requests
  // in order, and an op it does not support with a status message.
  bool sync(double seconds = 10.0) {
    const size_t before = count_text("status");
    send_text({{"op", "getParameters"}, {"parameterNames", nlohmann::json::array()}});
    return wait_for([&] { return count_text("status") > before; }, seconds);
  }

  // Channel ids by topic, from the first advertise.
  std::map<std::string, uint32_t> channels_by_topic() {
    std::map<std::string, uint32_t> ids;
    const nlohmann::json advertised = wait_text("advertise");
    for (const auto& c : advertised["channels"]) ids[c["topic"]] = c["id"];
    return ids;
  }

  // Subscribes to every advertised channel with subscription id = channel id.
  void subscribe_all() {
    nlohmann::json subs = nlohmann::json::array();
    for (const auto& [topic, id] : channels_by_topic())
      subs.push_back({{"id", id}, {"channelId", id}});
    send_text({{"op", "subscribe"}, {"subscriptions", subs}});
  }

  std::vector<bridge::MessageData> frames() {
    std::lock_guard<std::mutex> lock(mutex_);
    return frames_;
  }
  // When each frame arrived (monotonic_us), in the order of frames().
  std::vector<int64_t> frame_arrivals_us() {
    std::lock_guard<std::mutex> lock(mutex_);
    return arrivals_us_;
  }
  // The payloads (as JSON) that arrived on subscription `id`.
  std::vector<nlohmann::json> payloads(uint32_t id) {
    std::vector<nlohmann::json> out;
    for (const auto& f : frames())
      if (f.subscription_id == id) out.push_back(nlohmann::json::parse(f.payload));
    return out;
  }

 private:
  using Client = websocketpp::client<websocketpp::config::asio_client>;
  Client client_;
  Client::connection_ptr connection_;
  std::thread thread_;
  std::mutex mutex_;
  std::vector<nlohmann::json> texts_;
  std::vector<bridge::MessageData> frames_;
  std::vector<int64_t> arrivals_us_;
  std::atomic<bool> opened_{false};
  std::atomic<bool> failed_{false};
  std::atomic<bool> closed_{false};
};

}  // namespace slamnav::testing
