#pragma once
// Multi-process tests of an algorithm service: start it, wait until it reports on
// SERVICE_STATUS, then run slamnav-sim --direct through a scenario while `node` (the test's
// own subscriptions) spins. Stops the service with SIGTERM at the end.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "child_process.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/process_stats.hpp"
#include "slamnav/service_status_t.hpp"

namespace slamnav::testing {

// Returns the service's exit code (0 after a clean SIGTERM).
inline int run_service_under_sim(LcmNode& node, const std::string& name,
                                 std::vector<std::string> service_argv, const std::string& sim_bin,
                                 const std::string& scenario, const std::string& url,
                                 double speed = 4.0) {
  bool up = false;
  node.subscribe<service_status_t>(channels::kServiceStatus,
                                   [&](const service_status_t& s) { up |= s.name == name; });
  service_argv.insert(service_argv.end(), {"--lcm-url", url, "--log-level", "warn"});
  ChildProcess service(service_argv);
  const int64_t wait_until = monotonic_us() + 10'000'000;
  while (!up && monotonic_us() < wait_until) node.spin_once(20);
  EXPECT_TRUE(up) << name << " never reported";
  ChildProcess sim({sim_bin, "--direct", "--config", scenario, "--speed", std::to_string(speed),
                    "--lcm-url", url, "--log-level", "warn"});
  const int64_t deadline = monotonic_us() + 60'000'000;
  while (monotonic_us() < deadline && sim.running()) node.spin_once(10);
  for (int i = 0; i < 20; ++i) node.spin_once(10);  // what is still in flight
  EXPECT_EQ(sim.wait(), 0);
  return service.stop(SIGTERM);
}

}  // namespace slamnav::testing
