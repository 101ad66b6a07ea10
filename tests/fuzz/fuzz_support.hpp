#pragma once
// What the fuzz targets share: the readers under test take file paths, so an input is written to
// a file in a folder of the fuzzing process's own, under the name the reader expects.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

namespace slamnav::fuzz {

inline const std::string& scratch_dir() {
  static const std::string dir = [] {
    std::string pattern = "/tmp/slamnav-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    return pattern;
  }();
  return dir;
}

// Writes `size` bytes to `name` in the scratch folder and returns its path.
inline std::string write_input(const std::string& name, const uint8_t* data, size_t size) {
  const std::string path = scratch_dir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) std::abort();
  return path;
}

// Binary inputs are seeded from the project's own encoders rather than from files in the tree,
// so the seeds follow the formats: scripts/fuzz runs each such target once with
// SLAMNAV_FUZZ_WRITE_SEEDS=DIR, and the target's LLVMFuzzerInitialize writes its seeds there
// and exits.
template <class WriteSeeds>
void write_seeds_if_asked(WriteSeeds write_seeds) {
  const char* dir = std::getenv("SLAMNAV_FUZZ_WRITE_SEEDS");
  if (dir == nullptr) return;
  write_seeds([dir](const std::string& name, const std::string& bytes) {
    std::ofstream out(std::string(dir) + "/" + name, std::ios::binary | std::ios::trunc);
    out << bytes;
    if (!out) std::abort();
  });
  std::exit(0);
}

}  // namespace slamnav::fuzz
