#pragma once
// Keeps the latest service_status_t of every process and renders them as a table.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "slamnav/service_status_t.hpp"

namespace slamnav::status {

struct StatusConfig {
  double stale_after = 3.0;   // s without a status before a service is shown as "silent"
  double print_period = 1.0;  // s between tables in follow mode
  template <class V>
  void visit(V& v);
};

struct BoardRow {
  service_status_t status;
  int64_t received_monotonic_us = 0;
};

class StatusBoard {
 public:
  explicit StatusBoard(StatusConfig config) : config_(config) {}

  void update(const service_status_t& status, int64_t received_monotonic_us);
  size_t size() const { return rows_.size(); }
  bool is_silent(const BoardRow& row, int64_t now_monotonic_us) const;
  // One header line and one line per service, sorted by host then name.
  std::vector<std::string> render(int64_t now_monotonic_us) const;

 private:
  StatusConfig config_;
  std::map<std::pair<std::string, std::string>, BoardRow> rows_;  // (host, name)
};

// The text with control bytes (below 0x20, and 0x7f) written as \xNN: a name or message from
// the network must not move the cursor or rewrite the terminal it is printed on.
std::string printable(const std::string& text);
const char* state_name(int8_t state);

}  // namespace slamnav::status
