#pragma once
// The ODrive ASCII protocol's framing, shared by the driver and the emulator:
//   command [*checksum] [; comment] \n
// The checksum is the XOR of every byte before '*', in decimal (GCode style).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace slamnav::odrive {

uint8_t checksum(const std::string& text);
// "f 0" -> "f 0\n" or "f 0*<cs>\n".
std::string frame(const std::string& command, bool with_checksum);

// Splits a byte stream into lines; drops over-long lines (garbage without newlines).
class LineSplitter {
 public:
  static constexpr size_t kMaxLine = 256;
  void feed(const uint8_t* data, size_t size, std::vector<std::string>& lines);
  uint64_t overlong_lines() const { return overlong_; }

 private:
  std::string partial_;
  bool discarding_ = false;
  uint64_t overlong_ = 0;
};

struct ParsedLine {
  std::string body;  // without checksum, comment and surrounding spaces
  bool had_checksum = false;
};
// Strips the comment and verifies a checksum if present. nullopt: the checksum is wrong or
// malformed, or nothing is left.
std::optional<ParsedLine> parse_line(const std::string& line);

// Splits on spaces; "v 0 1.5 0" -> {"v", "0", "1.5", "0"}.
std::vector<std::string> split_words(const std::string& body);
// A finite number, or nullopt (also for trailing junk).
std::optional<double> parse_number(const std::string& word);

}  // namespace slamnav::odrive
