#pragma once
// Encoding and decoding LCM messages outside a live subscription: one way for every process
// that decodes received bytes or writes LCM log files itself.
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "slamnav/common/lcm_sizes.hpp"

namespace slamnav {

// The time stamps a live message may carry: from 0 (a simulation's start) to 2100-01-01.
// Handlers subtract them from each other, and one far outside (INT64_MIN, say) overflows the
// difference. Recorded logs are not held to it: a log with a broken clock (negative times in the
// infinite-corridor log) is still data, read in its order.
inline constexpr int64_t kMaxUtime = 4'102'444'800'000'000;

template <class Msg, class = void>
struct has_utime : std::false_type {};
template <class Msg>
struct has_utime<Msg, std::void_t<decltype(std::declval<Msg>().utime)>> : std::true_type {};

// Decodes `size` bytes into `msg`; false unless they are exactly one valid message. Array
// lengths the bytes could not hold are refused before anything is allocated (lcm_sizes.hpp).
template <class Msg>
bool decode_exact(const void* data, int64_t size, Msg& msg) {
  if (size < 0 || size > INT32_MAX || !lcm_sizes::declared_arrays_fit(data, size, msg))
    return false;
  return msg.decode(data, 0, static_cast<int>(size)) == static_cast<int>(size);
}

// decode_exact for live traffic (every subscription): also false unless the message's utime, if
// it has one, lies in 0 .. kMaxUtime.
template <class Msg>
bool decode_received(const void* data, int64_t size, Msg& msg) {
  if (!decode_exact(data, size, msg)) return false;
  if constexpr (has_utime<Msg>::value) return msg.utime >= 0 && msg.utime <= kMaxUtime;
  return true;
}

// Appends `msg` to an LCM log on `channel` with event time `utime` (us). Throws
// std::runtime_error naming `log_name` when the write fails.
template <class Msg>
void write_log_event(lcm::LogFile& log, const std::string& channel, int64_t utime, const Msg& msg,
                     const std::string& log_name) {
  std::vector<uint8_t> buffer(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
  lcm::LogEvent event{};
  event.timestamp = utime;
  event.channel = channel;
  event.datalen = static_cast<int32_t>(buffer.size());
  event.data = buffer.data();
  if (log.writeEvent(&event) != 0)
    throw std::runtime_error(log_name + ": cannot write the LCM log");
}

}  // namespace slamnav
