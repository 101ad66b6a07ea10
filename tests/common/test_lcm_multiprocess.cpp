// Two processes over UDP multicast on loopback, on a port of this test's own.
#include <gtest/gtest.h>

#include "child_process.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/process_stats.hpp"
#include "slamnav/velocity_command_t.hpp"
#include "test_lcm_url.hpp"

TEST(LcmMultiProcess, EchoProcessAnswersAndStopsCleanlyOnSigterm) {
  const std::string url = slamnav::testing::loopback_lcm_url();
  slamnav::LcmNode node("tester", url);
  std::vector<slamnav::velocity_command_t> replies;
  node.subscribe<slamnav::velocity_command_t>(
      "ECHO_OUT", [&](const slamnav::velocity_command_t& m) { replies.push_back(m); });

  slamnav::testing::ChildProcess echo({SLAMNAV_ECHO_BIN, "--lcm-url", url, "--log-level", "warn"});

  // The echo is ready when it first answers: keep asking until then (bounded at 10 s).
  slamnav::velocity_command_t ping{};
  ping.v = 0.123;
  ping.omega = -0.5;
  ping.source = "tester";
  const int64_t deadline = slamnav::monotonic_us() + 10'000'000;
  while (replies.empty() && slamnav::monotonic_us() < deadline) {
    node.publish("ECHO_IN", ping);
    node.spin_once(20);
  }
  ASSERT_FALSE(replies.empty()) << "no answer from the echo process on " << url;
  EXPECT_DOUBLE_EQ(replies[0].v, 0.123);
  EXPECT_DOUBLE_EQ(replies[0].omega, -0.5);
  EXPECT_EQ(replies[0].source, "echo");
  EXPECT_EQ(echo.stop(SIGTERM), 0);
}
