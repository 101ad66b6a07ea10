#include "slamnav/common/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace slamnav {

void write_atomically(const std::string& path,
                      const std::function<void(const std::string& tmp)>& write) {
  const std::filesystem::path target(path);
  const std::string tmp =
      (target.parent_path() / (target.stem().string() + ".tmp" + target.extension().string()))
          .string();
  try {
    write(tmp);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);  // no half-written file left beside the old one
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    throw std::runtime_error(path + ": cannot rename " + tmp +
                             " into place: " + std::strerror(errno));
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error(tmp + ": write failed");
  });
}

}  // namespace slamnav
