// What an ODrive answers on its ASCII port, read in chunks of any size: the line splitter, the
// line parser (checksum, comment) and the number parser, as the driver reads feedback.
// Checked beyond "no crash": no line is longer than the splitter's limit, and every parsed
// number is finite.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "base/odrive_ascii.hpp"

using namespace slamnav::odrive;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const size_t chunk = 1 + data[0] % 64;
  LineSplitter splitter;
  std::vector<std::string> lines;
  for (size_t i = 1; i < size; i += chunk)
    splitter.feed(data + i, std::min(chunk, size - i), lines);
  for (const std::string& line : lines) {
    if (line.size() > LineSplitter::kMaxLine) __builtin_trap();
    const auto parsed = parse_line(line);
    if (!parsed) continue;
    for (const std::string& word : split_words(parsed->body)) {
      const auto number = parse_number(word);
      if (number && !std::isfinite(*number)) __builtin_trap();
    }
  }
  return 0;
}
