#pragma once
// Headless Chromium driven over the DevTools protocol, for tests of the live view's page:
// start the browser, open a page, wait until a JavaScript condition holds, evaluate
// expressions and take a screenshot. No test framework of the browser's own (none is
// packaged in Debian); the protocol is JSON over a WebSocket (websocketpp, as the bridge).
#include <nlohmann/json.hpp>

#include <condition_variable>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include "base64.hpp"
#include "child_process.hpp"
#include "wait_for.hpp"

namespace slamnav::testing {

inline const char* kChromium = "/usr/bin/chromium";

class HeadlessBrowser {
 public:
  HeadlessBrowser(int width, int height) {
    char dir_template[] = "/tmp/slamnav-chromium-XXXXXX";
    if (!mkdtemp(dir_template)) throw std::runtime_error("mkdtemp failed");
    profile_dir_ = dir_template;
    // The flags of a browser on a machine with no network beyond loopback and no display. Its
    // own chatter (no D-Bus here) goes to /dev/null, not into the test's log.
    browser_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        "/bin/sh", "-c", "exec \"$0\" \"$@\" >/dev/null 2>&1", kChromium, "--headless",
        "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
        "--hide-scrollbars", "--force-device-scale-factor=1", "--remote-debugging-port=0",
        "--user-data-dir=" + profile_dir_,
        "--window-size=" + std::to_string(width) + "," + std::to_string(height), "about:blank"});
    std::string endpoint;
    if (!wait_for([&] { return read_endpoint(endpoint); }, 30.0))
      throw std::runtime_error("chromium did not open its DevTools port");
    connect(endpoint);
  }

  ~HeadlessBrowser() {
    client_.stop();
    if (thread_.joinable()) thread_.join();
    browser_->stop(SIGTERM);  // lets its helper processes end before the profile goes
    std::system(("rm -rf " + profile_dir_ + " 2>/dev/null").c_str());
  }

  // Opens `url` in a new tab and attaches to it.
  void open(const std::string& url) {
    const auto target = call("Target.createTarget", {{"url", "about:blank"}});
    const auto attached =
        call("Target.attachToTarget", {{"targetId", target["targetId"]}, {"flatten", true}});
    session_ = attached["sessionId"];
    call("Runtime.enable", nlohmann::json::object());
    call("Page.navigate", {{"url", url}});
  }

  // The value of a JavaScript expression (JSON-serialisable), or throws with the exception.
  nlohmann::json evaluate(const std::string& expression) {
    const auto r = call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}});
    if (r.contains("exceptionDetails"))
      throw std::runtime_error("page: " + r["exceptionDetails"].dump());
    return r["result"].value("value", nlohmann::json());
  }

  // Polls `expression` until it is true; false after `seconds`.
  bool wait_until(const std::string& expression, double seconds) {
    return wait_for(
        [&] {
          const auto v = evaluate("(() => { try { return !!(" + expression +
                                  "); } catch (e) { return false; } })()");
          return v.is_boolean() && v.get<bool>();
        },
        seconds);
  }

  // A left click at a point of the viewport (CSS pixels), as a user's: press, then release.
  void click(double x, double y) {
    for (const char* type : {"mousePressed", "mouseReleased"})
      call("Input.dispatchMouseEvent",
           {{"type", type}, {"x", x}, {"y", y}, {"button", "left"}, {"clickCount", 1}});
  }

  // A PNG of the viewport.
  std::string screenshot() {
    const auto r = call("Page.captureScreenshot", {{"format", "png"}});
    return decode_base64(r["data"]);
  }

  // Console messages and uncaught exceptions of the page so far (for a failing test's log).
  std::vector<std::string> console() {
    std::lock_guard<std::mutex> lock(mutex_);
    return console_;
  }

 private:
  using Client = websocketpp::client<websocketpp::config::asio_client>;

  bool read_endpoint(std::string& endpoint) {
    std::ifstream file(profile_dir_ + "/DevToolsActivePort");
    std::string port, path;
    if (!std::getline(file, port) || !std::getline(file, path)) return false;
    endpoint = "ws://127.0.0.1:" + port + path;
    return true;
  }

  void connect(const std::string& endpoint) {
    client_.clear_access_channels(websocketpp::log::alevel::all);
    client_.clear_error_channels(websocketpp::log::elevel::all);
    client_.init_asio();
    client_.set_max_message_size(256 << 20);
    client_.set_open_handler([this](websocketpp::connection_hdl) { opened_ = true; });
    client_.set_message_handler([this](websocketpp::connection_hdl, Client::message_ptr m) {
      receive(nlohmann::json::parse(m->get_payload()));
    });
    std::error_code ec;
    connection_ = client_.get_connection(endpoint, ec);
    if (ec) throw std::runtime_error("DevTools endpoint " + endpoint + ": " + ec.message());
    client_.connect(connection_);
    thread_ = std::thread([this] { client_.run(); });
    if (!wait_for([&] { return opened_.load(); }, 10.0))
      throw std::runtime_error("cannot connect to chromium's DevTools at " + endpoint);
  }

  void receive(const nlohmann::json& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (message.contains("id")) {
      replies_[message["id"]] = message;
      replied_.notify_all();
    } else if (message.value("method", "") == "Runtime.consoleAPICalled") {
      console_.push_back(message["params"]["args"].dump());
    } else if (message.value("method", "") == "Runtime.exceptionThrown") {
      console_.push_back(message["params"]["exceptionDetails"].dump());
    }
  }

  nlohmann::json call(const std::string& method, const nlohmann::json& params) {
    std::unique_lock<std::mutex> lock(mutex_);
    const int id = ++next_id_;
    nlohmann::json request = {{"id", id}, {"method", method}, {"params", params}};
    if (!session_.empty()) request["sessionId"] = session_;
    client_.send(connection_, request.dump(), websocketpp::frame::opcode::text);
    if (!replied_.wait_for(lock, std::chrono::seconds(30), [&] { return replies_.count(id) > 0; }))
      throw std::runtime_error("chromium did not answer " + method);
    const nlohmann::json reply = replies_[id];
    replies_.erase(id);
    if (reply.contains("error")) throw std::runtime_error(method + ": " + reply["error"].dump());
    return reply["result"];
  }

  std::string profile_dir_;
  std::unique_ptr<ChildProcess> browser_;
  Client client_;
  Client::connection_ptr connection_;
  std::thread thread_;
  std::atomic<bool> opened_{false};
  std::mutex mutex_;
  std::condition_variable replied_;
  std::map<int, nlohmann::json> replies_;
  std::vector<std::string> console_;
  std::string session_;
  int next_id_ = 0;
};

}  // namespace slamnav::testing
