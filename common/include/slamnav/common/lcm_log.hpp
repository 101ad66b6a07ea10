#pragma once
// Reading LCM log files (lcm-logger's format) event by event: the one way every tool reads them.
// Not through liblcm's reader: it allocates what an event's header declares before reading it
// (gigabytes from a few damaged bytes), and it stops at the first bytes that are not an event,
// losing the event before them and everything after. Here a header is checked against what the
// file still holds first, and bytes that are not a whole event are skipped up to the next event
// header, counted, and reported.
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace slamnav {

class LcmLogReader {
 public:
  // Throws std::runtime_error naming `path` when it cannot be opened.
  explicit LcmLogReader(const std::string& path);

  // The next whole event, valid until the next call; nullptr at the end of the file.
  const lcm::LogEvent* next();

  // Bytes skipped so far because they were not part of a whole event (a truncated end, a
  // damaged header, garbage between events), and where the first of them was (-1: none).
  int64_t skipped_bytes() const { return skipped_bytes_; }
  int64_t first_skipped_at() const { return first_skipped_at_; }
  bool damaged() const { return skipped_bytes_ > 0; }
  // What a user is told about a damaged log ("" when it was whole).
  std::string damage_note() const;
  const std::string& path() const { return path_; }

 private:
  // Moves to the next event header after `from` (or the end), counting what it passes.
  void skip_to_next_header(int64_t from);
  void count_skipped(int64_t at, int64_t bytes);

  std::string path_;
  std::unique_ptr<FILE, int (*)(FILE*)> file_;
  int64_t size_ = 0;
  lcm::LogEvent event_{};
  std::vector<uint8_t> data_;
  int64_t skipped_bytes_ = 0;
  int64_t first_skipped_at_ = -1;
};

}  // namespace slamnav
