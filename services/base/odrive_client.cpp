#include "odrive_client.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>

#include "slamnav/common/process_stats.hpp"

namespace slamnav::odrive {

OdriveClient::OdriveClient(SerialPort& port, double reply_timeout_s, bool use_checksum)
    : port_(port),
      timeout_ms_(std::max(1, static_cast<int>(std::lround(reply_timeout_s * 1000.0)))),
      use_checksum_(use_checksum) {}

void OdriveClient::send(const std::string& command) {
  port_.write_all(frame(command, use_checksum_));
}

void OdriveClient::drain_stale_input() {
  // After a timeout the late answer may still be on its way: listen one more reply period
  // and throw away whatever comes. (An answer later than twice the timeout could still be
  // taken for the next one's; the ASCII protocol has no request ids to tell them apart.)
  const int wait_ms = stale_possible_ ? timeout_ms_ : 0;
  const int64_t until = monotonic_us() + int64_t{wait_ms} * 1000;
  uint8_t buf[256];
  for (;;) {
    const int64_t left_ms = (until - monotonic_us() + 999) / 1000;
    if (port_.read_some(buf, sizeof(buf), static_cast<int>(std::max<int64_t>(0, left_ms))) == 0 &&
        left_ms <= 0) {
      break;
    }
  }
  lines_.clear();
  splitter_ = LineSplitter();
  stale_possible_ = false;
}

std::optional<std::string> OdriveClient::query(const std::string& command) {
  // A late answer to an earlier request must not be taken for this one's.
  if (stale_possible_ || !lines_.empty()) drain_stale_input();
  ++stats_.requests;
  send(command);
  const int64_t deadline = monotonic_us() + int64_t{timeout_ms_} * 1000;
  uint8_t buf[256];
  for (;;) {
    while (!lines_.empty()) {
      const std::string line = lines_.front();
      lines_.erase(lines_.begin());
      const auto parsed = parse_line(line);
      if (!parsed) {
        ++stats_.bad_lines;
        continue;
      }
      return parsed->body;
    }
    const int64_t left_ms = (deadline - monotonic_us() + 999) / 1000;
    if (left_ms <= 0) break;
    const size_t n = port_.read_some(buf, sizeof(buf), static_cast<int>(left_ms));
    splitter_.feed(buf, n, lines_);
  }
  ++stats_.timeouts;
  stale_possible_ = true;
  return std::nullopt;
}

std::optional<AxisFeedback> OdriveClient::feedback(int axis) {
  const auto reply = query(fmt::format("f {}", axis));
  if (!reply) return std::nullopt;
  const auto words = split_words(*reply);
  if (words.size() != 2) {
    ++stats_.bad_lines;
    return std::nullopt;
  }
  const auto pos = parse_number(words[0]);
  const auto vel = parse_number(words[1]);
  if (!pos || !vel) {
    ++stats_.bad_lines;
    return std::nullopt;
  }
  return AxisFeedback{*pos, *vel};
}

std::optional<double> OdriveClient::read_number(const std::string& property) {
  const auto reply = query("r " + property);
  if (!reply) return std::nullopt;
  const auto value = parse_number(*reply);
  if (!value) ++stats_.bad_lines;
  return value;
}

void OdriveClient::set_velocity(int axis, double turns_s) {
  send(fmt::format("v {} {:.6f} 0", axis, turns_s));
}

void OdriveClient::write(const std::string& property, const std::string& value) {
  send("w " + property + " " + value);
}

}  // namespace slamnav::odrive
