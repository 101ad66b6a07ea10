#pragma once
// A recorded LCM log (lcm-logger's, or a run's run.lcm) as an MCAP file with the live view's
// topics and schemas, so a run can be scrubbed in Foxglove or Lichtblick afterwards. Every
// message is converted as the bridge converts it live, with no rate limit; maps only when they
// changed. Log times are the log's event times, publish times the messages' own.
#include <cstdint>
#include <string>

namespace slamnav::bridge {

struct McapExportStats {
  uint64_t events = 0;       // read from the LCM log
  uint64_t messages = 0;     // written to the MCAP file
  uint64_t undecodable = 0;  // events on a known channel that are not its type, or refused
  uint64_t ignored = 0;      // events on channels the view does not show
  std::string damage_note;   // where a damaged or truncated log stopped ("": read to its end)
};

// Throws std::runtime_error naming the file when the log cannot be read (or holds no event)
// or the MCAP file cannot be written.
McapExportStats export_to_mcap(const std::string& lcm_log, const std::string& mcap_path);

}  // namespace slamnav::bridge
