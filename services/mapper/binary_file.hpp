#pragma once
// Little-endian records of the mapper's raw files (map.cells, graph.bin): a value written as
// its bytes, and a reader whose errors name the file and the part it ended in.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace slamnav::mapper {

template <class T>
void put(std::ofstream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

struct BinaryReader {
  std::ifstream in;
  std::string path;
  template <class T>
  T get(const char* what) {
    T v{};
    if (!in.read(reinterpret_cast<char*>(&v), sizeof(T))) {
      throw std::runtime_error(path + ": truncated (ends inside " + what + ")");
    }
    return v;
  }
  void expect(const char* text, const char* what) {
    std::string got(std::strlen(text), '\0');
    if (!in.read(got.data(), static_cast<std::streamsize>(got.size())) || got != text) {
      throw std::runtime_error(path + ": " + what);
    }
  }
};

}  // namespace slamnav::mapper
