// bridge.cpu_pct: slamnav-bridge's CPU (100 = one core) over a minute of the demo's stack at
// 1x (deploy profile sim-explore: the simulated office, emulated RPLIDAR and ODrive, mapper,
// planner exploring, controller) with one client subscribed to every channel, as the page
// does. bridge.map_latency_ms: the median time from a MAP_VISUAL message arriving on LCM to
// the same map (by its time stamp) arriving at that client over the WebSocket.
// bridge.lcm_listener_cpu_pct: in the same minute, the CPU of slamnav-status, which only
// listens: what any process on the stack's multicast group pays here for its traffic (LCM's
// udpm delivers every message to every process), so the bridge's own share can be read off.
#include <unistd.h>
#include <cstdio>

#include <climits>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "child_process.hpp"
#include "foxglove_client.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/time_units.hpp"
#include "slamnav/occupancy_grid_t.hpp"
#include "slamnav/service_status_t.hpp"
#include "test_lcm_url.hpp"

namespace {

constexpr double kWarmUpS = 10.0;
constexpr double kMeasureS = 60.0;

// User plus system CPU of a process so far, in seconds.
double cpu_seconds(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));  // after "pid (name) "
  std::string field;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && fields >> field; ++i)
    if (i == 14 || i == 15) ticks += std::stod(field);
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// What the bench's own LCM node sees: the bridge's port and CPU, and when each map arrived.
struct LcmSide {
  int port = 0;
  std::vector<double> cpu;  // the bridge's cpu_pct samples from measure_from on
  int64_t measure_from = INT64_MAX;
  std::map<int64_t, int64_t> map_arrival_us;  // by the map's utime

  void subscribe(slamnav::LcmNode& node) {
    node.subscribe<slamnav::service_status_t>(
        slamnav::channels::kServiceStatus, [this](const slamnav::service_status_t& s) {
          std::smatch m;
          if (s.name != "bridge") return;
          if (std::regex_search(s.detail, m, std::regex("port=([0-9]+)"))) port = std::stoi(m[1]);
          if (slamnav::monotonic_us() >= measure_from) cpu.push_back(s.cpu_pct);
        });
    node.subscribe<slamnav::occupancy_grid_t>(
        slamnav::channels::kMapVisual, [this](const slamnav::occupancy_grid_t& m) {
          map_arrival_us.emplace(m.utime, slamnav::monotonic_us());
        });
  }
};

bool start_stack(const std::string& deploy, const std::string& run, const std::string& url) {
  return std::system(("SLAMNAV_BIN=" + std::string(SLAMNAV_BIN_DIR) + " " + deploy +
                      " start sim-explore --run-dir " + run + " --lcm-url '" + url +
                      "' --set speed=1 --set duration=300 > " + run + "/deploy.log")
                         .c_str()) == 0;
}

void spin_until(slamnav::LcmNode& node, int64_t until_us) {
  while (slamnav::monotonic_us() < until_us) node.spin_once(10);
}

// For each map that reached the client: from its arrival on LCM to its arrival there.
std::vector<double> map_latencies_ms(slamnav::testing::FoxgloveClient& client, const LcmSide& lcm) {
  const uint32_t map_channel = client.channels_by_topic().at(slamnav::channels::kMapVisual);
  const auto frames = client.frames();
  const auto arrivals = client.frame_arrivals_us();
  std::vector<double> latency_ms;
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].subscription_id != map_channel) continue;
    const auto sent = lcm.map_arrival_us.find(static_cast<int64_t>(frames[i].time_ns / 1000));
    if (sent != lcm.map_arrival_us.end()) latency_ms.push_back((arrivals[i] - sent->second) / 1e3);
  }
  return latency_ms;
}

}  // namespace

int main() {
  using slamnav::monotonic_us;
  char pattern[] = "/tmp/slamnav-bench-bridge-XXXXXX";
  const std::string run = mkdtemp(pattern);
  const std::string url = slamnav::testing::loopback_lcm_url();
  const std::string bin = SLAMNAV_BIN_DIR;
  const std::string deploy = std::string(SLAMNAV_ROOT) + "/deploy/slamnav";
  if (!start_stack(deploy, run, url)) {
    std::fprintf(stderr, "bench_bridge: the demo's stack did not start (see %s)\n", run.c_str());
    return 1;
  }
  slamnav::LcmNode node("bench", url);
  LcmSide lcm;
  lcm.subscribe(node);
  slamnav::testing::ChildProcess bridge({bin + "/slamnav-bridge", "--listen", "127.0.0.1:0",
                                         "--lcm-url", url, "--log-level", "warn"});
  const int64_t wait_until = monotonic_us() + 20'000'000;
  while (lcm.port == 0 && monotonic_us() < wait_until) node.spin_once(20);
  if (lcm.port == 0) {
    std::fprintf(stderr, "bench_bridge: the bridge never reported its port\n");
    return 1;
  }
  slamnav::testing::FoxgloveClient client("ws://127.0.0.1:" + std::to_string(lcm.port));
  if (!client.wait_open()) return 1;
  client.subscribe_all();
  slamnav::testing::ChildProcess listener({bin + "/slamnav-status", "--lcm-url", url, "--once",
                                           std::to_string(kWarmUpS + kMeasureS + 30.0)});
  lcm.measure_from = monotonic_us() + slamnav::to_microseconds(kWarmUpS);
  spin_until(node, lcm.measure_from);
  const double listener_from = cpu_seconds(listener.pid());
  spin_until(node, lcm.measure_from + slamnav::to_microseconds(kMeasureS));
  const double listener_cpu_pct = (cpu_seconds(listener.pid()) - listener_from) / kMeasureS * 100;
  listener.stop(SIGTERM);
  const std::vector<double> latency_ms = map_latencies_ms(client, lcm);
  std::system((deploy + " stop " + run + " --timeout 30 > /dev/null").c_str());
  bridge.stop(SIGTERM);
  if (lcm.cpu.empty() || latency_ms.empty()) {
    std::fprintf(stderr, "bench_bridge: %zu CPU samples and %zu maps matched: nothing to report\n",
                 lcm.cpu.size(), latency_ms.size());
    return 1;
  }
  double cpu_sum = 0.0;
  for (double c : lcm.cpu) cpu_sum += c;
  std::printf("%zu maps over the WebSocket, %zu CPU samples\n", latency_ms.size(), lcm.cpu.size());
  slamnav::bench::report_figure("bridge.cpu_pct", cpu_sum / lcm.cpu.size(), "%");
  slamnav::bench::report_figure("bridge.map_latency_ms", slamnav::bench::median(latency_ms), "ms");
  slamnav::bench::report_figure("bridge.map_latency_p95_ms",
                                slamnav::bench::percentile(latency_ms, 0.95), "ms");
  slamnav::bench::report_figure("bridge.lcm_listener_cpu_pct", listener_cpu_pct, "%");
  return 0;
}
