#pragma once
// Encoding and decoding LCM messages outside a live subscription: one way for every process
// that decodes received bytes or writes LCM log files itself.
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "slamnav/common/lcm_sizes.hpp"

namespace slamnav {

// Decodes `size` bytes into `msg`; false unless they are exactly one valid message. Array
// lengths the bytes could not hold are refused before anything is allocated (lcm_sizes.hpp).
template <class Msg>
bool decode_exact(const void* data, int64_t size, Msg& msg) {
  if (size < 0 || size > INT32_MAX || !lcm_sizes::declared_arrays_fit(data, size, msg))
    return false;
  return msg.decode(data, 0, static_cast<int>(size)) == static_cast<int>(size);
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
