#pragma once
// The LCM side of a service process: typed subscriptions, timers on the node clock, the
// select loop (LCM plus watched device fds), SIGINT/SIGTERM shutdown and service_status_t at 1 Hz.
// Algorithms never see this class; a service's main wires it to its library.
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/common/node_clock.hpp"
#include "slamnav/common/process_stats.hpp"
#include "slamnav/service_status_t.hpp"

namespace slamnav {

// Local only: ttl=0 never leaves this machine (see README for the LAN profile).
inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

// The URL from --lcm-url if given, else $LCM_DEFAULT_URL, else kDefaultLcmUrl.
std::string resolve_lcm_url(const std::string& option);

class LcmNode {
 public:
  // Messages each subscription may hold unhandled before LCM drops them.
  static constexpr int kQueueCapacity = 2000;
  // Throws std::runtime_error naming the URL when LCM cannot be opened.
  LcmNode(std::string service_name, const std::string& url);
  ~LcmNode();
  LcmNode(const LcmNode&) = delete;
  LcmNode& operator=(const LcmNode&) = delete;

  template <class Msg>
  void subscribe(const std::string& channel, std::function<void(const Msg&)> handler) {
    add_raw_subscription(channel, [this, channel,
                                   handler = std::move(handler)](const lcm::ReceiveBuffer* rbuf) {
      Msg msg;
      if (!decode_received(rbuf->data, rbuf->data_size, msg)) {
        report_decode_error(channel, Msg::getTypeName(), rbuf->data_size);
        return;
      }
      // Which channel's message failed is what a user needs to find the sender.
      try {
        handler(msg);
      } catch (const std::exception& e) {
        report_error("handling " + channel + " (" + Msg::getTypeName() + ") failed: " + e.what());
      }
    });
  }

  // Member-function handler: node.subscribe("LIDAR_SCAN", this, &Mapper::on_scan).
  template <class Msg, class C>
  void subscribe(const std::string& channel, C* object, void (C::*method)(const Msg&)) {
    subscribe<Msg>(channel, [object, method](const Msg& m) { (object->*method)(m); });
  }

  template <class Msg>
  void publish(const std::string& channel, const Msg& msg) {
    if (lcm_.publish(channel, &msg) != 0) report_error("cannot publish on " + channel);
  }

  // Calls `fn` every `period_s` seconds of node time (simulated time when a simulator runs).
  void every(double period_s, std::function<void()> fn);
  // Runs once when the loop ends (e.g. the base commands zero velocity).
  void on_shutdown(std::function<void()> fn);
  // Calls `on_readable` whenever `fd` has input (a serial device), inside the same loop as
  // the LCM handlers, so a service needs no threads. unwatch_fd before closing the fd.
  void watch_fd(int fd, std::function<void()> on_readable);
  void unwatch_fd(int fd);

  void set_state(int8_t state) { state_ = state; }
  void set_detail(std::string detail) { detail_ = std::move(detail); }
  // Logs, counts and keeps the error for service_status_t.last_error.
  void report_error(const std::string& message);
  const std::string& last_error() const { return last_error_; }

  // Handles messages and timers until request_stop() or SIGINT/SIGTERM; returns 0.
  int run();
  // One loop iteration waiting at most max_wait_ms for a message; false once stop is requested.
  bool spin_once(int max_wait_ms);
  void request_stop();
  bool stop_requested() const;

  int64_t now_utime() const { return clock_.now_utime(); }
  const NodeClock& clock() const { return clock_; }
  const std::string& name() const { return name_; }
  lcm::LCM& lcm() { return lcm_; }

  // SIGINT and SIGTERM make every LcmNode's run() return. Call once in main.
  static void install_signal_handlers();

 private:
  struct RawSubscription;
  struct FdWatch {
    int fd;
    std::function<void()> on_readable;
  };
  struct Timer {
    int64_t period_us;
    int64_t next_utime;
    std::function<void()> fn;
  };

  void add_raw_subscription(const std::string& channel,
                            std::function<void(const lcm::ReceiveBuffer*)> handler);
  void report_decode_error(const std::string& channel, const char* type, uint32_t bytes);
  void run_timed(const std::function<void()>& fn);
  void fire_due_timers();
  int next_wait_ms(int max_wait_ms) const;
  void publish_status_if_due();
  void wait_and_dispatch(int wait_ms);
  service_status_t make_status();

  std::string name_;
  lcm::LCM lcm_;
  NodeClock clock_;
  std::vector<std::unique_ptr<RawSubscription>> subscriptions_;
  std::vector<Timer> timers_;
  std::vector<FdWatch> fd_watches_;
  std::vector<std::function<void()>> shutdown_hooks_;
  bool stop_ = false;

  int8_t state_ = service_status_t::STATE_STARTING;
  std::string detail_;
  std::string last_error_;
  int32_t error_count_ = 0;
  int64_t loops_ = 0;
  double loop_us_sum_ = 0.0;
  double loop_us_max_ = 0.0;
  int64_t loops_in_period_ = 0;
  int64_t next_status_monotonic_us_ = 0;
  CpuMeter cpu_;
};

}  // namespace slamnav
