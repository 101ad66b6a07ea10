// What a WebSocket client sends the bridge (the first byte picks a text frame, a binary frame or
// a published command's JSON): each is parsed or refused with the error the bridge answers with
// (ProtocolError, or std::invalid_argument for a command), nothing else. Checked beyond "no
// crash": a command that is accepted has finite coordinates.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "bridge/foxglove_messages.hpp"
#include "bridge/foxglove_protocol.hpp"
#include "slamnav/common/channels.hpp"

using namespace slamnav::bridge;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    if (data[0] % 3 == 0) {
      parse_client_text(bytes);
    } else if (data[0] % 3 == 1) {
      parse_client_binary(bytes);
    } else {
      const auto c = command_from_client(slamnav::channels::kNavigationCommand, bytes, 1'000'000);
      if (!std::isfinite(c.x) || !std::isfinite(c.y)) __builtin_trap();
    }
  } catch (const ProtocolError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
