#include <gtest/gtest.h>

#include "slamnav/common/config.hpp"
#include "status/status_board.hpp"

using slamnav::service_status_t;
using slamnav::status::StatusBoard;
using slamnav::status::StatusConfig;

namespace {
service_status_t status_of(const std::string& name, const std::string& host, int8_t state) {
  service_status_t s{};
  s.name = name;
  s.host = host;
  s.state = state;
  return s;
}
}  // namespace

TEST(StatusBoard, KeepsLatestPerServiceAndHost) {
  StatusBoard board(StatusConfig{});
  board.update(status_of("lidar", "pi", service_status_t::STATE_ERROR), 0);
  board.update(status_of("lidar", "pi", service_status_t::STATE_OK), 10);
  board.update(status_of("lidar", "laptop", service_status_t::STATE_OK), 10);
  EXPECT_EQ(board.size(), 2u);
  const auto lines = board.render(20);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_NE(lines[1].find("laptop"), std::string::npos);  // sorted by host
  EXPECT_NE(lines[2].find(" ok "), std::string::npos);
}

TEST(StatusBoard, ServiceWithoutRecentStatusIsSilent) {
  StatusConfig config;
  config.stale_after = 2.0;
  StatusBoard board(config);
  board.update(status_of("mapper", "pi", service_status_t::STATE_OK), 0);
  EXPECT_NE(board.render(1'000'000)[1].find(" ok "), std::string::npos);
  EXPECT_NE(board.render(3'000'000)[1].find("silent"), std::string::npos);
}

TEST(StatusBoard, ShowsTheDetailWhenOkAndTheLastErrorOtherwise) {
  StatusBoard board(StatusConfig{});
  auto s = status_of("lidar", "pi", service_status_t::STATE_OK);
  s.detail = "scans=12";
  s.last_error = "no such device; retrying";
  board.update(s, 0);
  EXPECT_NE(board.render(1)[1].find("scans=12"), std::string::npos);
  s.state = service_status_t::STATE_ERROR;
  board.update(s, 0);
  EXPECT_NE(board.render(1)[1].find("no such device"), std::string::npos);
}

TEST(StatusConfig, RejectsNonPositivePeriods) {
  EXPECT_THROW(slamnav::config::load_string<StatusConfig>("print_period: 0"),
               slamnav::config::ConfigError);
}

TEST(StatusBoard, ControlBytesFromTheNetworkArePrintedEscaped) {
  StatusBoard board(StatusConfig{});
  auto s = status_of("map\x1b[2Jper", "pi\r", service_status_t::STATE_OK);
  s.detail =
      "ok\n\x07"
      "done\x7f";
  board.update(s, 0);
  const std::string line = board.render(1)[1];
  for (const char ch : line) {
    const auto byte = static_cast<unsigned char>(ch);
    EXPECT_TRUE(byte >= 0x20 && byte != 0x7f) << "byte " << static_cast<int>(byte);
  }
  EXPECT_NE(line.find("map\\x1b[2Jper"), std::string::npos) << line;
  EXPECT_NE(line.find("ok\\x0a\\x07done\\x7f"), std::string::npos) << line;
  EXPECT_EQ(slamnav::status::printable("plain text, 5 m/s"), "plain text, 5 m/s");
}
