#include "slamnav/common/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace slamnav {

namespace {

// Flushes a file (or a folder: its entries) to the disk; throws naming it when that fails.
void sync_to_disk(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path + ": cannot open to sync: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw std::runtime_error(path + ": fsync failed: " + std::strerror(err));
}

}  // namespace

void write_atomically(const std::string& path,
                      const std::function<void(const std::string& tmp)>& write) {
  const std::filesystem::path target(path);
  const std::string tmp =
      (target.parent_path() / (target.stem().string() + ".tmp" + target.extension().string()))
          .string();
  try {
    write(tmp);
    // The data reach the disk before the name does: after a power cut the file is the old one
    // or the new one, not an empty new one.
    sync_to_disk(tmp, O_RDONLY);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);  // no half-written file left beside the old one
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    throw std::runtime_error(path + ": cannot rename " + tmp +
                             " into place: " + std::strerror(errno));
  }
  const std::string folder = target.has_parent_path() ? target.parent_path().string() : ".";
  sync_to_disk(folder, O_RDONLY | O_DIRECTORY);  // the rename itself
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error(tmp + ": write failed");
  });
}

}  // namespace slamnav
