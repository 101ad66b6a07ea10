// base.watchdog_stop_ms: time from the last velocity command a sender published to the zero
// velocity reaching the ODrive, through the real slamnav-base process, LCM and the emulator.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <vector>

#include "bench_support.hpp"
#include "child_process.hpp"
#include "emulators/odrive_emulator.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/velocity_command_t.hpp"
#include "test_lcm_url.hpp"

namespace {

constexpr int kTrials = 10;

}  // namespace

int main() {
  char pattern[] = "/tmp/slamnav-bench-base-XXXXXX";
  const std::string link = std::string(mkdtemp(pattern)) + "/ttyACM0";
  slamnav::emulators::OdriveEmulator odrive(link);
  const std::string url = slamnav::testing::loopback_lcm_url();
  slamnav::LcmNode node("bench", url);
  slamnav::testing::ChildProcess base(
      {SLAMNAV_BASE_BIN, "--device", link, "--lcm-url", url, "--log-level", "warn"});

  auto spin_for = [&](double seconds) {
    const int64_t until = slamnav::monotonic_us() + static_cast<int64_t>(seconds * 1e6);
    while (slamnav::monotonic_us() < until) node.spin_once(5);
  };
  auto command = [&](double v) {
    slamnav::velocity_command_t c{};
    c.utime = slamnav::monotonic_us();
    c.v = v;
    c.source = "bench";
    node.publish(slamnav::channels::kVelocityCommand, c);
  };

  std::vector<double> stops_ms;
  for (int trial = 0; trial < kTrials * 3 && static_cast<int>(stops_ms.size()) < kTrials; ++trial) {
    for (int i = 0; i < 25; ++i) {  // drive for half a second at 50 Hz
      command(0.1);
      spin_for(0.02);
    }
    const int64_t last = slamnav::monotonic_us();
    command(0.1);
    // The first zero velocity the ODrive got for the left axis after the last command.
    std::optional<int64_t> zero_at;
    const int64_t deadline = last + 2'000'000;
    while (slamnav::monotonic_us() < deadline &&
           !(zero_at = odrive.first_command_after(0, last, 0.0)))
      node.spin_once(2);
    if (zero_at) stops_ms.push_back((*zero_at - last) / 1000.0);
  }
  base.stop(SIGTERM);
  if (stops_ms.empty()) {
    std::fprintf(stderr, "bench_base: the base never stopped the motors\n");
    return 1;
  }
  std::sort(stops_ms.begin(), stops_ms.end());
  std::printf("%-28s %10s %10s %10s\n", "watchdog stop (ms)", "min", "median", "max");
  std::printf("%-28s %10.1f %10.1f %10.1f\n", "last command -> zero", stops_ms.front(),
              stops_ms[stops_ms.size() / 2], stops_ms.back());
  slamnav::bench::report_figure("base.watchdog_stop_ms", stops_ms.back(), "ms");
  slamnav::bench::report_figure("base.watchdog_stop_ms_median", stops_ms[stops_ms.size() / 2],
                                "ms");
  return 0;
}
