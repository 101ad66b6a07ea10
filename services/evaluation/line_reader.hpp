#pragma once
// Reads a text file line by line, gzip-compressed or plain (zlib reads both).
#include <zlib.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace slamnav::eval {

class ReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class LineReader {
 public:
  // Throws ReadError naming the file when it cannot be opened.
  explicit LineReader(const std::string& path);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // False at the end of the file. A last line without a newline is still returned.
  bool next(std::string& line);
  size_t line_number() const { return line_number_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  gzFile file_ = nullptr;
  size_t line_number_ = 0;
  std::vector<char> buffer_;
};

// Whitespace-separated fields of a line.
std::vector<std::string> split_fields(const std::string& line);
// Strict numbers: the whole field must parse and be finite. False otherwise.
bool parse_double(const std::string& field, double& out);
bool parse_int(const std::string& field, long& out);

}  // namespace slamnav::eval
