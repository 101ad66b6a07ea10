#pragma once
// Little-endian integers in byte strings: both wire formats of the bridge (the Foxglove
// WebSocket protocol's binary frames, MCAP records) use them.
#include <cstdint>
#include <string>

namespace slamnav::bridge {

inline void put_le(std::string& out, uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

// `bytes` bytes at `at`; the caller has checked that they are there.
inline uint64_t get_le(const std::string& in, size_t at, int bytes) {
  uint64_t value = 0;
  for (int i = 0; i < bytes; ++i)
    value |= static_cast<uint64_t>(static_cast<uint8_t>(in[at + i])) << (8 * i);
  return value;
}

}  // namespace slamnav::bridge
