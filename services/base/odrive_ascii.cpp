#include "odrive_ascii.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace slamnav::odrive {
namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}
}  // namespace

uint8_t checksum(const std::string& text) {
  uint8_t cs = 0;
  for (char c : text) cs ^= static_cast<uint8_t>(c);
  return cs;
}

std::string frame(const std::string& command, bool with_checksum) {
  if (!with_checksum) return command + "\n";
  return command + "*" + std::to_string(checksum(command)) + "\n";
}

void LineSplitter::feed(const uint8_t* data, size_t size, std::vector<std::string>& lines) {
  for (size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n') {
      if (!discarding_ && !partial_.empty()) lines.push_back(partial_);
      partial_.clear();
      discarding_ = false;
      continue;
    }
    if (discarding_) continue;
    if (partial_.size() >= kMaxLine) {
      ++overlong_;
      partial_.clear();
      discarding_ = true;  // until the next newline
      continue;
    }
    partial_.push_back(c);
  }
}

std::optional<ParsedLine> parse_line(const std::string& line) {
  std::string text = line.substr(0, line.find(';'));
  ParsedLine out;
  const auto star = text.find('*');
  if (star != std::string::npos) {
    const std::string digits = trim(text.substr(star + 1));
    const auto value = parse_number(digits);
    if (!value || *value < 0 || *value > 255 || digits.find('.') != std::string::npos)
      return std::nullopt;
    if (checksum(text.substr(0, star)) != static_cast<uint8_t>(*value)) return std::nullopt;
    text = text.substr(0, star);
    out.had_checksum = true;
  }
  out.body = trim(text);
  if (out.body.empty()) return std::nullopt;
  return out;
}

std::vector<std::string> split_words(const std::string& body) {
  std::istringstream in(body);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::optional<double> parse_number(const std::string& word) {
  if (word.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (errno != 0 || end != word.c_str() + word.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace slamnav::odrive
