// slamnav-lcm-relay --a URL --b URL [--drop 0.1] [--seed 1]
// Forwards every message between two LCM networks in both directions, dropping a share of
// them at random: a lossy link for tests (a robot on a bad Wi-Fi).
#include <poll.h>
#include <spdlog/spdlog.h>
#include <lcm/lcm-cpp.hpp>

#include <csignal>
#include <random>
#include <string_view>
#include <unordered_set>

#include "slamnav/common/logging.hpp"
#include "slamnav/common/service.hpp"

namespace {

// A message's identity, to recognise the copies the relay itself published (an LCM instance
// hears its own messages; without this they would bounce back and forth).
size_t digest(const std::string& channel, const void* data, size_t size) {
  return std::hash<std::string_view>{}(channel) ^
         (std::hash<std::string_view>{}({static_cast<const char*>(data), size}) << 1);
}

class Relay {
 public:
  Relay(lcm::LCM& from, lcm::LCM& to, double drop, std::mt19937& rng)
      : to_(to), drop_(drop), rng_(rng) {
    from.subscribe(".*", &Relay::forward, this);
  }
  // Messages this relay put on `from` (by the other direction): heard back, not forwarded.
  std::unordered_multiset<size_t>* echoes_in = nullptr;
  std::unordered_multiset<size_t> sent;
  size_t forwarded = 0, dropped = 0;

 private:
  void forward(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    const size_t id = digest(channel, buffer->data, buffer->data_size);
    if (echoes_in) {
      const auto echo = echoes_in->find(id);
      if (echo != echoes_in->end()) {
        echoes_in->erase(echo);
        return;
      }
    }
    // SERVICE_STATUS stays lossless: tests find the services through it.
    if (channel != "SERVICE_STATUS" &&
        std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < drop_) {
      ++dropped;
      return;
    }
    sent.insert(id);
    to_.publish(channel, buffer->data, buffer->data_size);
    ++forwarded;
  }
  lcm::LCM& to_;
  double drop_;
  std::mt19937& rng_;
};

volatile std::sig_atomic_t g_stop = 0;

}  // namespace

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-lcm-relay", [&] {
    CLI::App app{"Forward LCM traffic between two URLs, dropping a share of it"};
    std::string a, b;
    double drop = 0.0;
    int seed = 1;
    app.add_option("--a", a, "first LCM URL")->required();
    app.add_option("--b", b, "second LCM URL")->required();
    app.add_option("--drop", drop, "share of messages dropped, each way")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--seed", seed);
    slamnav::parse_options(app, argc, argv);
    slamnav::init_logging("relay", "info");
    lcm::LCM la(a), lb(b);
    if (!la.good() || !lb.good()) throw std::runtime_error("cannot open " + (la.good() ? b : a));
    std::mt19937 rng(static_cast<unsigned>(seed));
    Relay ab(la, lb, drop, rng), ba(lb, la, drop, rng);
    ab.echoes_in = &ba.sent;  // what b->a published on a comes back to a's subscriber
    ba.echoes_in = &ab.sent;
    std::signal(SIGTERM, [](int) { g_stop = 1; });
    std::signal(SIGINT, [](int) { g_stop = 1; });
    pollfd fds[2] = {{la.getFileno(), POLLIN, 0}, {lb.getFileno(), POLLIN, 0}};
    while (!g_stop) {
      if (::poll(fds, 2, 100) <= 0) continue;
      if (fds[0].revents & POLLIN) la.handle();
      if (fds[1].revents & POLLIN) lb.handle();
    }
    spdlog::info("forwarded {} and {}, dropped {} and {}", ab.forwarded, ba.forwarded, ab.dropped,
                 ba.dropped);
    return 0;
  });
}
