#include "status_board.hpp"

#include <spdlog/fmt/fmt.h>

#include "slamnav/common/config.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav::status {

template <class V>
void StatusConfig::visit(V& v) {
  v("stale_after", stale_after, config::positive<double>());
  v("print_period", print_period, config::positive<double>());
}
template void StatusConfig::visit(config::Loader&);
template void StatusConfig::visit(config::Dumper&);

std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (byte < 0x20 || byte == 0x7f)
      out += fmt::format("\\x{:02x}", byte);
    else
      out += ch;
  }
  return out;
}

const char* state_name(int8_t state) {
  switch (state) {
    case service_status_t::STATE_STARTING:
      return "starting";
    case service_status_t::STATE_OK:
      return "ok";
    case service_status_t::STATE_DEGRADED:
      return "degraded";
    case service_status_t::STATE_ERROR:
      return "error";
    case service_status_t::STATE_STOPPING:
      return "stopped";
    case service_status_t::STATE_LOST:
      return "lost";
    default:
      return "?";
  }
}

void StatusBoard::update(const service_status_t& status, int64_t received_monotonic_us) {
  rows_[{status.host, status.name}] = {status, received_monotonic_us};
}

bool StatusBoard::is_silent(const BoardRow& row, int64_t now_monotonic_us) const {
  return to_seconds(now_monotonic_us - row.received_monotonic_us) > config_.stale_after;
}

std::vector<std::string> StatusBoard::render(int64_t now_monotonic_us) const {
  std::vector<std::string> lines;
  lines.push_back(fmt::format("{:<14} {:<12} {:>7} {:<9} {:>9} {:>9} {:>6} {:>8} {:>6}  {}",
                              "service", "host", "pid", "state", "loop_ms", "max_ms", "cpu%",
                              "rss_MB", "errors", "detail (ok) / last error"));
  for (const auto& [key, row] : rows_) {
    const auto& s = row.status;
    const char* state = is_silent(row, now_monotonic_us) ? "silent" : state_name(s.state);
    // A recovered service's last error is history: show what it is doing instead.
    const bool ok = s.state == service_status_t::STATE_OK && !is_silent(row, now_monotonic_us);
    const std::string& note = ok || s.last_error.empty() ? s.detail : s.last_error;
    lines.push_back(
        fmt::format("{:<14} {:<12} {:>7} {:<9} {:>9.3f} {:>9.3f} {:>6.1f} {:>8.1f} {:>6}  {}",
                    printable(s.name), printable(s.host), s.pid, state, s.loop_ms_mean,
                    s.loop_ms_max, s.cpu_pct, s.rss_mb, s.error_count, printable(note)));
  }
  return lines;
}

}  // namespace slamnav::status
