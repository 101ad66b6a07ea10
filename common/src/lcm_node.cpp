#include "slamnav/common/lcm_node.hpp"

#include <signal.h>
#include <sys/select.h>
#include <unistd.h>

#include <spdlog/spdlog.h>
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "slamnav/common/channels.hpp"
#include "slamnav/common/time_units.hpp"
#include "slamnav/sim_clock_t.hpp"

namespace slamnav {
namespace {

std::atomic<bool> g_signal_stop{false};

void handle_stop_signal(int) {
  g_signal_stop = true;
}

constexpr int64_t kStatusPeriodUs = 1000000;
// Longest wait in one select: bounds how late a stop request or timer is noticed.
constexpr int kMaxWaitMs = 50;
// Messages handled after the first in one wake-up at most (a flood must not starve devices).
constexpr int kMaxDrainedMessages = 256;

std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

}  // namespace

std::string resolve_lcm_url(const std::string& option) {
  if (!option.empty()) return option;
  if (const char* env = std::getenv("LCM_DEFAULT_URL"); env != nullptr && *env != '\0') return env;
  return kDefaultLcmUrl;
}

struct LcmNode::RawSubscription {
  LcmNode* node;
  std::function<void(const lcm::ReceiveBuffer*)> handler;

  static void dispatch(const lcm::ReceiveBuffer* rbuf, const std::string&, RawSubscription* self) {
    self->node->run_timed([&] { self->handler(rbuf); });
  }
};

LcmNode::LcmNode(std::string service_name, const std::string& url)
    : name_(std::move(service_name)), lcm_(url) {
  if (!lcm_.good()) {
    throw std::runtime_error("cannot open LCM at '" + url +
                             "' (a udpm URL needs a multicast route; see README, 'Networking')");
  }
  subscribe<sim_clock_t>(channels::kSimClock, [this](const sim_clock_t& tick) {
    const bool switching = !clock_.simulated();
    clock_.on_sim_clock(tick.utime, tick.speed);
    if (switching) {
      spdlog::info("following the simulator's clock (speed {}x)", tick.speed);
      // Timers set in wall-clock time would wait decades of simulated time.
      for (auto& t : timers_) t.next_utime = clock_.now_utime() + t.period_us;
    }
  });
  next_status_monotonic_us_ = monotonic_us() + kStatusPeriodUs;
}

LcmNode::~LcmNode() = default;

void LcmNode::add_raw_subscription(const std::string& channel,
                                   std::function<void(const lcm::ReceiveBuffer*)> handler) {
  subscriptions_.push_back(
      std::make_unique<RawSubscription>(RawSubscription{this, std::move(handler)}));
  lcm::Subscription* sub =
      lcm_.subscribeFunction(channel, &RawSubscription::dispatch, subscriptions_.back().get());
  // LCM keeps 30 unhandled messages per subscription and drops the rest. Odometry at 50 Hz in a
  // simulation at 10x is 500 a second: a 60 ms stall (a map publish) lost odometry and the
  // mapper's priors with it. Keep a few seconds' worth.
  if (sub != nullptr) sub->setQueueCapacity(kQueueCapacity);
}

void LcmNode::every(double period_s, std::function<void()> fn) {
  const auto period_us = to_microseconds(period_s);
  if (period_us <= 0) throw std::invalid_argument("timer period must be > 0 s");
  timers_.push_back({period_us, now_utime() + period_us, std::move(fn)});
}

void LcmNode::on_shutdown(std::function<void()> fn) {
  shutdown_hooks_.push_back(std::move(fn));
}

void LcmNode::watch_fd(int fd, std::function<void()> on_readable) {
  unwatch_fd(fd);
  fd_watches_.push_back({fd, std::move(on_readable)});
}

void LcmNode::unwatch_fd(int fd) {
  fd_watches_.erase(std::remove_if(fd_watches_.begin(), fd_watches_.end(),
                                   [fd](const FdWatch& w) { return w.fd == fd; }),
                    fd_watches_.end());
}

void LcmNode::report_error(const std::string& message) {
  ++error_count_;
  last_error_ = message;
  spdlog::error("{}", message);
}

void LcmNode::report_decode_error(const std::string& channel, const char* type, uint32_t bytes) {
  ++error_count_;
  last_error_ = "channel " + channel + ": " + std::to_string(bytes) +
                " bytes that are not a valid " + type +
                " (or its utime is not within 0 .. 2100-01-01)";
  // A wrong sender floods: log the first and then every 100th.
  if (error_count_ == 1 || error_count_ % 100 == 0) {
    spdlog::warn("{} (errors so far: {})", last_error_, error_count_);
  }
}

void LcmNode::run_timed(const std::function<void()>& fn) {
  const int64_t start = monotonic_us();
  try {
    fn();
  } catch (const std::exception& e) {
    report_error(std::string("handler failed: ") + e.what());
  }
  const auto elapsed = static_cast<double>(monotonic_us() - start);
  ++loops_;
  ++loops_in_period_;
  loop_us_sum_ += elapsed;
  loop_us_max_ = std::max(loop_us_max_, elapsed);
}

void LcmNode::fire_due_timers() {
  // Index loop: a timer callback may add timers.
  for (size_t i = 0; i < timers_.size(); ++i) {
    const int64_t now = now_utime();
    if (timers_[i].next_utime > now) continue;
    // Skip missed periods rather than firing a burst after a stall.
    while (timers_[i].next_utime <= now) timers_[i].next_utime += timers_[i].period_us;
    run_timed(timers_[i].fn);
  }
}

int LcmNode::next_wait_ms(int max_wait_ms) const {
  int64_t wait_us = int64_t{max_wait_ms} * 1000;
  for (const auto& t : timers_) wait_us = std::min(wait_us, clock_.wall_us_until(t.next_utime));
  wait_us = std::min(wait_us, std::max<int64_t>(0, next_status_monotonic_us_ - monotonic_us()));
  return static_cast<int>((wait_us + 999) / 1000);
}

service_status_t LcmNode::make_status() {
  service_status_t s;
  s.utime = now_utime();
  s.name = name_;
  static const std::string host = host_name();
  s.host = host;
  s.pid = static_cast<int32_t>(getpid());
  s.state = state_;
  s.loops = loops_;
  s.loop_ms_mean =
      loops_in_period_ > 0
          ? static_cast<float>(loop_us_sum_ / static_cast<double>(loops_in_period_) / 1e3)
          : 0.0f;
  s.loop_ms_max = static_cast<float>(loop_us_max_ / 1e3);
  s.cpu_pct = static_cast<float>(cpu_.sample());
  s.rss_mb = static_cast<float>(resident_mb());
  s.error_count = error_count_;
  s.last_error = last_error_;
  s.detail = detail_;
  loops_in_period_ = 0;
  loop_us_sum_ = 0.0;
  loop_us_max_ = 0.0;
  return s;
}

void LcmNode::publish_status_if_due() {
  // Status is about the process, so it follows the wall clock, not the simulated one.
  const int64_t now = monotonic_us();
  if (now < next_status_monotonic_us_) return;
  next_status_monotonic_us_ = now + kStatusPeriodUs;
  publish(channels::kServiceStatus, make_status());
}

bool LcmNode::spin_once(int max_wait_ms) {
  if (stop_requested()) return false;
  fire_due_timers();
  publish_status_if_due();
  wait_and_dispatch(next_wait_ms(std::min(max_wait_ms, kMaxWaitMs)));
  return !stop_requested();
}

void LcmNode::wait_and_dispatch(int wait_ms) {
  fd_set readable;
  FD_ZERO(&readable);
  const int lcm_fd = lcm_.getFileno();
  int max_fd = lcm_fd;
  FD_SET(lcm_fd, &readable);
  for (const auto& w : fd_watches_) {
    FD_SET(w.fd, &readable);
    max_fd = std::max(max_fd, w.fd);
  }
  timeval timeout{wait_ms / 1000, (wait_ms % 1000) * 1000};
  const int ready = select(max_fd + 1, &readable, nullptr, nullptr, &timeout);
  if (ready < 0) {
    if (errno != EINTR) report_error(std::string("select failed: ") + std::strerror(errno));
    return;
  }
  if (ready == 0) return;
  if (FD_ISSET(lcm_fd, &readable)) {
    if (lcm_.handle() != 0) report_error("LCM receive failed");
    // Everything already waiting too, before the devices are read: after this process waited
    // for a CPU, a device read must be stamped by the newest SIM_CLOCK, not one queued behind it.
    for (int i = 0; i < kMaxDrainedMessages && lcm_.handleTimeout(0) > 0; ++i) {
    }
  }
  // Copy: a handler may unwatch (a device that disconnected).
  const auto watches = fd_watches_;
  for (const auto& w : watches) {
    if (FD_ISSET(w.fd, &readable)) run_timed(w.on_readable);
  }
}

int LcmNode::run() {
  if (state_ == service_status_t::STATE_STARTING) state_ = service_status_t::STATE_OK;
  while (spin_once(kMaxWaitMs)) {
  }
  spdlog::info("stopping");
  for (auto& hook : shutdown_hooks_) run_timed(hook);
  state_ = service_status_t::STATE_STOPPING;
  publish(channels::kServiceStatus, make_status());
  return 0;
}

void LcmNode::request_stop() {
  stop_ = true;
}

bool LcmNode::stop_requested() const {
  return stop_ || g_signal_stop;
}

void LcmNode::install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = handle_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: the blocking select returns at once
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace slamnav
