#include "line_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace slamnav::eval {

LineReader::LineReader(const std::string& path) : path_(path), buffer_(1 << 16) {
  if (std::filesystem::is_directory(path)) throw ReadError(path + ": is a directory, not a log");
  file_ = gzopen(path.c_str(), "rb");
  if (file_ == nullptr) throw ReadError(path + ": cannot open: " + std::strerror(errno));
  gzbuffer(file_, 1 << 17);
}

LineReader::~LineReader() {
  if (file_ != nullptr) gzclose(file_);
}

bool LineReader::next(std::string& line) {
  line.clear();
  for (;;) {
    if (gzgets(file_, buffer_.data(), static_cast<int>(buffer_.size())) == nullptr) {
      int err = 0;
      const char* message = gzerror(file_, &err);
      if (err != Z_OK && err != Z_STREAM_END) {
        throw ReadError(path_ + ":" + std::to_string(line_number_ + 1) + ": " + message +
                        " (a damaged or cut gzip file)");
      }
      if (line.empty()) return false;
      ++line_number_;
      return true;
    }
    line.append(buffer_.data());
    if (!line.empty() && line.back() == '\n') {
      line.pop_back();
      if (!line.empty() && line.back() == '\r') line.pop_back();
      ++line_number_;
      return true;
    }
  }
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) fields.emplace_back(line, start, i - start);
  }
  return fields;
}

bool parse_double(const std::string& field, double& out) {
  if (field.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(field.c_str(), &end);
  return errno == 0 && end == field.c_str() + field.size() && std::isfinite(out);
}

bool parse_int(const std::string& field, long& out) {
  if (field.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtol(field.c_str(), &end, 10);
  return errno == 0 && end == field.c_str() + field.size();
}

}  // namespace slamnav::eval
