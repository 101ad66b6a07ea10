#pragma once
// Reads a text file line by line, gzip-compressed or plain (zlib reads both).
#include <zlib.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "dataset.hpp"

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

// Calls `row` with the numbers of every data line of `path` that has exactly `columns`
// finite numbers; other lines are reported in `report` and skipped ('#' lines are comments).
template <class Row>
void read_number_rows(const std::string& path, size_t columns, ReadReport& report, Row row);

// Whitespace-separated fields of a line.
std::vector<std::string> split_fields(const std::string& line);
// Strict numbers: the whole field must parse and be finite. False otherwise.
bool parse_double(const std::string& field, double& out);
bool parse_int(const std::string& field, long& out);

template <class Row>
void read_number_rows(const std::string& path, size_t columns, ReadReport& report, Row row) {
  LineReader in(path);
  std::string line;
  std::vector<double> v(columns);
  while (in.next(line)) {
    ++report.lines;
    const auto f = split_fields(line);
    if (f.empty() || f[0][0] == '#') continue;
    bool ok = f.size() == columns;
    for (size_t i = 0; ok && i < columns; ++i) ok = parse_double(f[i], v[i]);
    if (!ok) {
      report.skip(path, in.line_number(),
                  "expected " + std::to_string(columns) + " finite numbers");
      continue;
    }
    row(v);
  }
}

}  // namespace slamnav::eval
